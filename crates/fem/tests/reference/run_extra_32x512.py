"""Usage: python3 run_extra_32x512.py {20|10|5|default}
Single extra fine run (32x512, ~200k dofs, ~2 min): graded clamped 20 deg.
Result merged into reference.json under c_clamped_cut_n2_graded['20']['extra_32x512']."""
import os
os.environ.setdefault("OMP_NUM_THREADS", "1"); os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import json, math, sys
import axisym_fe as fe
if len(sys.argv) > 1 and sys.argv[1] == "default":
    r = fe.run_hemisphere(n=2, R=0.015, h=0.001, nt=32, nm=512, k=3, E=76.7e9, nu=0.17, rho=2200.0)
    print(r)
    d = json.load(open("reference.json"))
    e = d["a_default_n2"]
    e["extra_check_32x512"] = dict(ndof=r["ndof"], f_Hz=r["freqs"][0], K=r["bryan"][0], time_s=r["time"],
                                   note="uniform 32x512 run; Richardson on 8x128,16x256,32x512 below")
    fs = [x["f_Hz"] for x in e["raw"]] + [r["freqs"][0]]
    e["richardson_with_32x512"] = fe.richardson(fs)
    json.dump(d, open("reference.json", "w"), indent=1, sort_keys=True)
    print(e["richardson_with_32x512"])
    sys.exit(0)
ang = float(sys.argv[1]) if len(sys.argv) > 1 else 20.0
r = fe.run_hemisphere(n=2, R=0.015, h=0.001, nt=32, nm=512, theta0=math.radians(ang), k=3,
                      grading_theta=fe.grading_clamp_theta(2.5), grading_rho=fe.grading_both_faces(2.5),
                      E=76.7e9, nu=0.17, rho=2200.0)
print(r)
d = json.load(open("reference.json"))
e = d["c_clamped_cut_n2_graded"][str(int(ang))]
e["extra_32x512"] = dict(ndof=r["ndof"], f_Hz=r["freqs"][0], K=r["bryan"][0], time_s=r["time"])
fs = [x["f_Hz"] for x in e["raw"]] + [r["freqs"][0]]
e["richardson_with_32x512"] = fe.richardson(fs)
json.dump(d, open("reference.json", "w"), indent=1, sort_keys=True)
print(e["richardson_with_32x512"])
