#!/usr/bin/env python3
"""Post-processing of reference.json: singular-term fits for the clamped
cases, selection of the recommended values, summary table (markdown) in
summary.md and a 'summary' block in reference.json."""
import json, math, os
import numpy as np
import axisym_fe as fe

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "reference.json")
d = json.load(open(OUT))

LAM_CF = None
try:
    from wedge_exponent import roots
    LAM_CF = roots(0.17, math.pi / 2, "disp", "traction")[0]
except Exception:
    LAM_CF = 0.8046011059977906
P_SING = 2 * LAM_CF   # asymptotic order of frequency error on uniform meshes


def fit3(hs, fs, p1, p2):
    """Exact fit f = f_inf + a h^p1 + b h^p2 through 3 points."""
    A = np.array([[1.0, h ** p1, h ** p2] for h in hs])
    return float(np.linalg.solve(A, np.array(fs))[0])


def clamped_fit(entry):
    fs = [r["f_Hz"] for r in entry["raw"]]
    hs = [1.0 / r["nm"] for r in entry["raw"]]
    e1 = fit3(hs[-3:], fs[-3:], P_SING, 4.0)
    e0 = fit3(hs[-4:-1], fs[-4:-1], P_SING, 4.0)
    # two-point Richardson with the asymptotic singular order
    e2 = fs[-1] + (fs[-1] - fs[-2]) / (2 ** P_SING - 1)
    return dict(p_singular=P_SING, f_fit_last3=e1, f_fit_prev3=e0, f_richardson_p_sing=e2,
                err=max(abs(e1 - e0), abs(e1 - e2)))


summary = {}
rows = []


def add(label, key, entry, note=""):
    f, e = entry["f_extrapolated_Hz"], entry["f_error_estimate_Hz"]
    fin = entry["raw"][-1]
    row = dict(case=label, f_Hz=f, err_Hz=e, p_obs=entry["p_observed"],
               p_seq=entry["p_observed_sequence"], finest_mesh=fin["mesh"], finest_ndof=fin["ndof"],
               f_finest_Hz=fin["f_Hz"], K=entry["K_extrapolated"], K_err=entry["K_error_estimate"],
               f_rayleigh_Hz=entry.get("rayleigh_inextensional_f0_Hz"),
               ratio_rayleigh=entry.get("ratio_fe_over_rayleigh"), source=key, note=note)
    if "richardson_with_32x512" in entry:
        rr = entry["richardson_with_32x512"]
        ex = entry.get("extra_32x512") or entry.get("extra_check_32x512")
        row.update(f_Hz=rr["extrapolated"], err_Hz=rr["error_estimate"], p_obs=rr["p_obs"],
                   p_seq=rr["p_obs_sequence"], finest_mesh="32x512", finest_ndof=ex["ndof"],
                   f_finest_Hz=ex["f_Hz"], K=ex["K"])
        if row["ratio_rayleigh"]:
            row["ratio_rayleigh"] = row["f_Hz"] / row["f_rayleigh_Hz"]
    rows.append(row)
    return row


a = d["a_default_n2"]
add("(a) default R=15mm h=1mm n=2", "a_default_n2", a)
if "a_default_n2_isoparametric_geometry" in d:
    add("(a') default, isoparametric geometry", "a_default_n2_isoparametric_geometry",
        d["a_default_n2_isoparametric_geometry"], "cross-check")
bf = d.get("b_R_over_h_series_n2_aspect1_meshes", {})
bu = d.get("b_R_over_h_series_n2", {})
for q in ("10", "15", "20", "30", "40", "60"):
    cands = []
    if q in bf: cands.append(("b_R_over_h_series_n2_aspect1_meshes", bf[q]))
    if q in bu: cands.append(("b_R_over_h_series_n2", bu[q]))
    if not cands:
        continue
    # recommended: smaller error estimate; error enlarged to cover the other series
    key, best = min(cands, key=lambda c: c[1].get("richardson_with_32x512", {}).get("error_estimate", c[1]["f_error_estimate_Hz"]))
    r = add(f"(b) R/h={q} n=2", key, best)
    notes = []
    for k2, c in cands:
        if k2 == key:
            continue
        spread = abs(c["f_extrapolated_Hz"] - best["f_extrapolated_Hz"])
        ok = spread <= c["f_error_estimate_Hz"] + best["f_error_estimate_Hz"]
        if not ok:
            r["err_Hz"] = max(r["err_Hz"], spread)
        notes.append(f"other series {k2}: {c['f_extrapolated_Hz']:.4f} +- {c['f_error_estimate_Hz']:.2g} "
                     f"({'consistent' if ok else 'INCONSISTENT, err enlarged'})")
    r["note"] = "; ".join(notes)
for ang in ("5", "10", "20"):
    cu = d.get("c_clamped_cut_n2", {}).get(ang)
    cg = d.get("c_clamped_cut_n2_graded", {}).get(ang)
    if cu is None:
        continue
    fit = clamped_fit(cu)
    cu["singular_fit"] = fit
    if cg is not None:
        r = add(f"(c) clamped theta0={ang} deg n=2 (graded)", "c_clamped_cut_n2_graded", cg)
        spread = abs(r["f_Hz"] - fit["f_fit_last3"])
        r["err_Hz"] = max(r["err_Hz"], spread)
        r["note"] = (f"graded q={cg.get('grading_q')}; uniform-mesh (up to 16x256) singular fit "
                     f"f_inf + a h^{P_SING:.3f} + b h^4 gives {fit['f_fit_last3']:.5f}; err covers both")
    else:
        r = add(f"(c) clamped theta0={ang} deg n=2 (uniform, singular fit)", "c_clamped_cut_n2", cu)
        r["f_Hz"] = fit["f_fit_last3"]; r["err_Hz"] = max(fit["err"], abs(fit["f_fit_last3"] - cu["raw"][-1]["f_Hz"]) / 2)
        r["note"] = "3-term fit f_inf + a h^1.609 + b h^4"
if "d_default_n3" in d:
    add("(d) default n=3", "d_default_n3", d["d_default_n3"])
if "check_thin_hemisphere_R_over_h_200_aspect1" in d:
    add("check: thin hemisphere R/h=200 n=2, aspect-1 meshes", "check_thin_hemisphere_R_over_h_200_aspect1",
        d["check_thin_hemisphere_R_over_h_200_aspect1"], "only 3 meshes: error estimate = |f_ext - f_finest|")
if False and "check_thin_hemisphere_R_over_h_200" in d:
    add("check: thin hemisphere R/h=200 n=2 (K check)", "check_thin_hemisphere_R_over_h_200",
        d["check_thin_hemisphere_R_over_h_200"], "f not converged to high accuracy (pre-asymptotic), K converged")

summary["rows"] = rows
summary["clamped_free_corner_exponent_nu0.17"] = LAM_CF
summary["Lambda_rayleigh_n2"] = 21 / (120 * math.log(2) - 74)
d["summary"] = summary


def clean(o):
    if isinstance(o, dict):
        return {k: clean(v) for k, v in o.items()}
    if isinstance(o, list):
        return [clean(v) for v in o]
    if isinstance(o, float) and not math.isfinite(o):
        return None
    return o


d = clean(d)
json.dump(d, open(OUT, "w"), indent=1, sort_keys=True, allow_nan=False)

lines = ["| case | f (Hz) | err (Hz) | p_obs (last) | p_obs sequence | finest mesh (ndof) | f finest (Hz) | K (Bryan, signed) | Rayleigh f0 (Hz) | f/f0 |",
         "|---|---|---|---|---|---|---|---|---|---|"]
for r in rows:
    ps = ", ".join("%.2f" % p for p in r["p_seq"])
    f0 = "%.3f" % r["f_rayleigh_Hz"] if r["f_rayleigh_Hz"] else "-"
    rat = "%.5f" % r["ratio_rayleigh"] if r["ratio_rayleigh"] else "-"
    lines.append(f"| {r['case']} | {r['f_Hz']:.5f} | {r['err_Hz']:.2g} | {r['p_obs']:.2f} | {ps} | "
                 f"{r['finest_mesh']} ({r['finest_ndof']}) | {r['f_finest_Hz']:.4f} | {r['K']:.7f} | {f0} | {rat} |")
open(os.path.join(HERE, "summary.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
for ang in ("5", "10", "20"):
    cu = d.get("c_clamped_cut_n2", {}).get(ang)
    if cu:
        print(ang, cu["singular_fit"])

# raw per-mesh tables
def raw_table(title, e):
    L = [f"\n#### {title}\n", "| mesh (nt x nm) | ndof | f (Hz) | K |", "|---|---|---|---|"]
    for x in e["raw"]:
        L.append(f"| {x['mesh']} | {x['ndof']} | {x['f_Hz']:.7f} | {x['K']:.9f} |")
    if "extra_32x512" in e:
        x = e["extra_32x512"]
        L.append(f"| 32x512 | {x['ndof']} | {x['f_Hz']:.7f} | {x['K']:.9f} |")
    if "extra_check_32x512" in e:
        x = e["extra_check_32x512"]
        L.append(f"| 32x512 | {x['ndof']} | {x['f_Hz']:.7f} | {x['K']:.9f} |")
    return L
L = ["\n### Raw values per mesh (lowest mode of the harmonic)"]
L += raw_table("(a) default n=2 (exact geometry)", d["a_default_n2"])
L += raw_table("(a') default n=2 (isoparametric geometry)", d["a_default_n2_isoparametric_geometry"])
for q in ("10", "15", "20", "30", "40", "60"):
    L += raw_table(f"(b) R/h={q}, uniform 1x16..16x256", d["b_R_over_h_series_n2"][q])
    L += raw_table(f"(b) R/h={q}, aspect-1 meshes", d["b_R_over_h_series_n2_aspect1_meshes"][q])
for a_ in ("5", "10", "20"):
    L += raw_table(f"(c) clamped {a_} deg, uniform meshes", d["c_clamped_cut_n2"][a_])
    L += raw_table(f"(c) clamped {a_} deg, graded meshes (q=2.5)", d["c_clamped_cut_n2_graded"][a_])
L += raw_table("(d) default n=3", d["d_default_n3"])
L += raw_table("R/h=200 (aspect-1 meshes)", d["check_thin_hemisphere_R_over_h_200_aspect1"])
open(os.path.join(HERE, "summary.md"), "a").write("\n".join(L) + "\n")
