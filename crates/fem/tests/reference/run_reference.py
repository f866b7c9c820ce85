#!/usr/bin/env python3
"""Driver: runs the reference cases and merges the results into reference.json.
Usage:  python3 run_reference.py CASE [CASE ...]
CASES: rigid default ratios clamped n3 ring thin all
Each case is a separate short run; results are merged into reference.json."""
import os
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import sys, json, math, time
import numpy as np
import axisym_fe as fe

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "reference.json")
MAT = dict(E=76.7e9, nu=0.17, rho=2200.0)
R0, H0 = 0.015, 0.001
MESHES = [(1, 16), (2, 32), (4, 64), (8, 128), (16, 256)]


def load():
    if os.path.exists(OUT):
        with open(OUT) as f:
            return json.load(f)
    return {}


def save(d):
    d["_meta"] = {
        "generated_by": "axisym_fe.py / run_reference.py (independent numpy/scipy Fourier axisymmetric 3-D FE)",
        "element": "9-node Lagrange quad on meridian section, exact (rho,theta) geometry, 4x4 Gauss, consistent mass",
        "material": MAT, "R_default": R0, "h_default": H0,
        "displacement_convention": "u_r=U cos n phi, u_phi=V sin n phi, u_z=W cos n phi",
        "bryan_factor_definition": "K = 2 int rho U V dV / (n int rho (U^2+V^2+W^2) dV); with this sign convention K<0 for the wineglass mode (thin ring: -2/(n^2+1)); |K| is the usual Bryan factor",
        "richardson": "last 3 meshes (refinement ratio 2 in both directions): observed p, f_ext = f3 + (f3-f2)/(2^p-1); error_estimate = max(|f_ext-f3|, |f_ext - f_ext(previous triplet)|)",
        "date_utc": time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime()),
    }
    with open(OUT + ".tmp", "w") as f:
        json.dump(d, f, indent=1, sort_keys=True)
    os.replace(OUT + ".tmp", OUT)


def study(n=2, R=R0, h=H0, theta0=0.0, meshes=MESHES, k=4, geom="exact", label="", grading=None):
    raw = []
    for nt, nm in meshes:
        gt = gr = None
        if grading is not None:
            gt = fe.grading_clamp_theta(q=grading); gr = fe.grading_both_faces(q=grading)
        r = fe.run_hemisphere(n=n, R=R, h=h, nt=nt, nm=nm, theta0=theta0, k=k, geom=geom,
                              grading_theta=gt, grading_rho=gr, **MAT)
        raw.append(dict(mesh=f"{nt}x{nm}", nt=nt, nm=nm, ndof=r["ndof"], f_Hz=r["freqs"][0],
                        f_next_modes_Hz=r["freqs"][1:], K=r["bryan"][0],
                        rim_mid_UVW_mode0=r["rim_UVW"], time_s=round(r["time"], 2)))
        print(f"  {label} n={n} {nt}x{nm} ndof={r['ndof']} f={r['freqs'][0]:.7f} K={r['bryan'][0]:.8f} "
              f"next={r['freqs'][1]:.1f} ({r['time']:.1f}s)", flush=True)
    fs = [x["f_Hz"] for x in raw]
    Ks = [x["K"] for x in raw]
    rf = fe.richardson(fs)
    rk = fe.richardson(Ks)
    res = dict(n=n, R=R, h=h, R_over_h=R / h, theta0_deg=math.degrees(theta0), grading_q=grading,
               clamped_cut=theta0 > 0, geometry=geom,
               f_extrapolated_Hz=rf["extrapolated"], f_error_estimate_Hz=rf["error_estimate"],
               p_observed=rf["p_obs"], p_observed_sequence=rf["p_obs_sequence"],
               K_extrapolated=rk.get("extrapolated"), K_error_estimate=rk.get("error_estimate"),
               K_p_observed=rk.get("p_obs"), raw=raw)
    if n == 2 and theta0 == 0.0:
        f0 = fe.rayleigh_inextensional(R, h, n=2, **MAT)
        res["rayleigh_inextensional_f0_Hz"] = f0
        res["ratio_fe_over_rayleigh"] = rf["extrapolated"] / f0
    print(f"  => f = {rf['extrapolated']:.6f} +- {rf['error_estimate']:.2g} Hz, p_obs = {rf['p_obs']:.3f} "
          f"(seq {['%.2f' % p for p in rf['p_obs_sequence']]}), K = {rk.get('extrapolated'):.8f}", flush=True)
    return res


def case_rigid(d):
    out = {}
    for geom in ("exact", "iso"):
      for n in (0, 1):
        rows = []
        for nt, nm in MESHES[:4]:
            r = fe.run_hemisphere(n=n, R=R0, h=H0, nt=nt, nm=nm, k=4, geom=geom, **MAT)
            rows.append(dict(mesh=f"{nt}x{nm}", ndof=r["ndof"], freqs_Hz=r["freqs"],
                             K_of_modes=r["bryan"]))
            print(f"  rigid {geom} n={n} {nt}x{nm}: {['%.4g' % f for f in r['freqs']]}", flush=True)
        out[f"n{n}_{geom}_geometry"] = rows
    out["note"] = ("n=0: two zero modes (z-translation W=1; rigid rotation about z, V=r); "
                   "n=1: two zero modes (x-translation U=1,V=-1, K=-1; rotation about y, U=z,V=-z,W=-r). "
                   "Isoparametric geometry: r,z are in the FE space, so all rigid modes are exact: "
                   "|f| ~ 0.01-0.1 Hz is round-off (lambda/lambda_1 ~ 1e-12). Exact (rho,theta) geometry: "
                   "translations exact (round-off), rotations (V=r, or U=z,V=-z,W=-r) are not polynomial in "
                   "the element coordinates, their 'zero' frequency converges to 0 as O(h^2) in f (O(h^4) in lambda).")
    d["rigid_body_check"] = out


def case_default(d):
    d["a_default_n2"] = study(label="default")
    # the extra 32x512 check is computed by: python3 run_extra_32x512.py default


def case_default_iso(d):
    d["a_default_n2_isoparametric_geometry"] = study(geom="iso", meshes=MESHES, label="default-iso")


def case_ratios(d, ratios=(10, 15, 20, 30, 40, 60)):
    out = d.get("b_R_over_h_series_n2", {})
    for q in ratios:
        out[str(q)] = study(R=R0, h=R0 / q, label=f"R/h={q}")
        d["b_R_over_h_series_n2"] = out
        save(d)


def case_ratios_fine(d, ratios=(10, 15, 20, 30, 40, 60)):
    """Same R/h series with meshes whose meridian/thickness element aspect
    ratio is ~1 (nm0 = 2^round(log2(pi/2 R/h)) elements along the meridian
    per element through the thickness): shorter pre-asymptotic range for
    thin shells."""
    out = d.get("b_R_over_h_series_n2_aspect1_meshes", {})
    for q in ratios:
        nm0 = 2 ** int(round(math.log2(math.pi / 2 * q)))
        meshes = [(1, nm0), (2, 2 * nm0), (4, 4 * nm0), (8, 8 * nm0)]
        out[str(q)] = study(R=R0, h=R0 / q, meshes=meshes, label=f"R/h={q} fine")
        d["b_R_over_h_series_n2_aspect1_meshes"] = out
        save(d)


def case_clamped(d, angles=(5, 10, 20)):
    out = d.get("c_clamped_cut_n2", {})
    for a in angles:
        out[str(a)] = study(theta0=math.radians(a), label=f"clamp {a}deg")
        d["c_clamped_cut_n2"] = out
        save(d)


def case_clamped_graded(d, angles=(5, 10, 20), q=2.5):
    """Clamped cuts with meshes power-graded (q) toward the clamped face
    (C1 blend over the first quarter of the meridian elements) and toward
    both shell faces through the thickness, to control the clamped/free
    corner singularity u ~ rho^0.8046 (nu=0.17), see wedge_exponent.py."""
    out = d.get("c_clamped_cut_n2_graded", {})
    meshes = [(2, 32), (4, 64), (8, 128), (16, 256)]
    for a in angles:
        out[str(a)] = study(theta0=math.radians(a), label=f"clamp {a}deg graded", meshes=meshes, grading=q)
        d["c_clamped_cut_n2_graded"] = out
        save(d)


def case_n3(d):
    d["d_default_n3"] = study(n=3, label="n=3")


def case_thin(d):
    """Bryan factor check on a thin hemisphere (R/h=200): inextensional
    theory gives |K| ~ 0.277 for n=2."""
    d["check_thin_hemisphere_R_over_h_200"] = study(R=R0, h=R0 / 200, label="R/h=200",
                                                    meshes=[(1, 32), (2, 64), (4, 128), (8, 256)])
    d["check_thin_hemisphere_R_over_h_200_aspect1"] = study(R=R0, h=R0 / 200, label="R/h=200 fine",
                                                    meshes=[(1, 256), (2, 512), (4, 1024)])


def case_ring(d):
    """Bryan factor check on a thin ring: rectangular section, radius a,
    radial width t, axial height b=3t: in-plane n=2 bending mode, thin-ring
    inextensional theory K = -2/(n^2+1) = -0.4 (with this sign convention)."""
    a = 0.015
    out = {}
    for ratio in (20, 50, 100):
        t = a / ratio; b = 3 * t
        rows = []
        for ne in ((2, 2), (4, 4), (8, 8)):
            r_n = fe.grid_coords(ne[0], a - t / 2, a + t / 2)
            z_n = fe.grid_coords(ne[1], -b / 2, b / 2)
            mesh = fe.Mesh(r_n, z_n, "rect")
            K, M, Ms = fe.assemble(mesh, 2, MAT["E"], MAT["nu"], MAT["rho"], ng=4, geom="iso")
            T = fe.constraint_T(mesh, 2)
            lam, X, nd = fe.solve_modes(K, M, T, k=4)
            f = fe.freq_from_eig(lam)
            Ks = [fe.bryan_factor(X[:, i], Ms, 2) for i in range(X.shape[1])]
            # in-plane bending mode: the one with the largest |K|
            i = int(np.argmax(np.abs(Ks)))
            # thin-ring in-plane inextensional frequency
            I = b * t ** 3 / 12; A = b * t
            n = 2
            w = math.sqrt(MAT["E"] * I / (MAT["rho"] * A * a ** 4) * n ** 2 * (n ** 2 - 1) ** 2 / (n ** 2 + 1))
            rows.append(dict(mesh=f"{ne[0]}x{ne[1]}", freqs_Hz=f.tolist(), K_of_modes=Ks,
                             inplane_mode_index=i, K_inplane=Ks[i], f_inplane_Hz=f[i],
                             f_thin_ring_theory_Hz=w / (2 * math.pi)))
            print(f"  ring a/t={ratio} {ne}: f={f[i]:.3f} (theory {w/2/math.pi:.3f}) K={Ks[i]:.6f}", flush=True)
        out[str(ratio)] = rows
    out["theory_K"] = -2 / (2 ** 2 + 1)
    d["check_thin_ring_K"] = out


CASES = dict(rigid=case_rigid, default=case_default, iso=case_default_iso, ratios=case_ratios, ratios_fine=case_ratios_fine,
             clamped=case_clamped, clamped_graded=case_clamped_graded, n3=case_n3, ring=case_ring, thin=case_thin)

if __name__ == "__main__":
    names = sys.argv[1:] or ["rigid", "default"]
    if names == ["all"]:
        names = list(CASES)
    for nm in names:
        t0 = time.time()
        print(f"== case {nm}", flush=True)
        d = load()
        CASES[nm](d)
        save(d)
        print(f"== case {nm} done in {time.time() - t0:.1f}s", flush=True)
