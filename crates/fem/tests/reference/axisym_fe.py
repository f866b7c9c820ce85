#!/usr/bin/env python3
"""
Independent semi-analytical (Fourier) axisymmetric finite-element model of a
hemispherical (or spherical-cap) shell treated as a full 3-D isotropic elastic
solid.

Displacement for circumferential harmonic n (cylindrical r, phi, z):
    u_r   = U(r,z) cos(n phi)
    u_phi = V(r,z) sin(n phi)
    u_z   = W(r,z) cos(n phi)

Strains (all 1/r terms kept):
    e_rr  = U_r                      (cos)
    e_pp  = (U + n V)/r              (cos)
    e_zz  = W_z                      (cos)
    g_rz  = U_z + W_r                (cos)
    g_rp  = -n U/r + V_r - V/r       (sin)
    g_pz  = V_z - n W/r              (sin)
Both cos^2 and sin^2 integrate to pi over phi (n >= 1), so the common factor
pi is dropped from K and M (it does not change eigenvalues).  For n = 0 the
same formulas are used; V then represents the (decoupled) torsional field.

Meridian section: annular sector rho in [R-h/2, R+h/2], theta in [theta0, pi/2]
(theta from the +z pole), r = rho sin(theta), z = rho cos(theta).
9-node Lagrange quadrilaterals, consistent mass, Gauss quadrature (default 4x4).
Geometry: 'exact' (default) maps each element linearly in (rho, theta) and then
exactly to (r, z) (element edges lie exactly on the arcs / rays); 'iso' uses
standard isoparametric quadratic geometry through the 9 nodes (placed exactly
on the arcs).

Axis regularity for the closed cap (theta0 = 0), nodes on r = 0:
    n = 0 : U = V = 0
    n = 1 : W = 0, U + V = 0  (V = -U, master dof U)
    n >= 2: U = V = W = 0
Optional clamp of the cut face theta = theta0 > 0 (all dofs zero).

Eigenproblem K x = omega^2 M x solved with scipy.sparse.linalg.eigsh in
shift-invert mode (sigma < 0, so that rigid-body modes are captured).
"""
import os
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import math
import time
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

DEFAULT = dict(R=0.015, h=0.001, E=76.7e9, nu=0.17, rho=2200.0)


# ----------------------------------------------------------------------------
# shape functions
# ----------------------------------------------------------------------------
def _q1d(x):
    """1-D quadratic Lagrange on nodes -1, 0, 1: values and derivatives."""
    N = np.array([0.5 * x * (x - 1.0), 1.0 - x * x, 0.5 * x * (x + 1.0)])
    dN = np.array([x - 0.5, -2.0 * x, x + 0.5])
    return N, dN


def shape9(xi, eta):
    """9-node tensor-product Lagrange; local node (a,b) -> index 3*b + a,
    a = index along xi (rho / first direction), b = index along eta."""
    Nx, dNx = _q1d(xi)
    Ne, dNe = _q1d(eta)
    N = np.outer(Ne, Nx).ravel()        # index b*3 + a
    dNdxi = np.outer(Ne, dNx).ravel()
    dNdeta = np.outer(dNe, Nx).ravel()
    return N, dNdxi, dNdeta


def gauss(ng):
    x, w = np.polynomial.legendre.leggauss(ng)
    X, Y = np.meshgrid(x, x, indexing="ij")
    W = np.outer(w, w)
    return X.ravel(), Y.ravel(), W.ravel()


# ----------------------------------------------------------------------------
# mesh
# ----------------------------------------------------------------------------
def grid_coords(n_el, lo, hi, grading=None):
    """Node coordinates of a 1-D quadratic mesh (2*n_el+1 nodes).
    grading: None (uniform) or callable s in [0,1] -> [0,1] applied to the
    element-end coordinates; mid nodes are at the parametric middle."""
    s_end = np.linspace(0.0, 1.0, n_el + 1)
    if grading is not None:
        s_end = grading(s_end)
    x_end = lo + (hi - lo) * s_end
    x = np.empty(2 * n_el + 1)
    x[0::2] = x_end
    x[1::2] = 0.5 * (x_end[:-1] + x_end[1:])
    return x


class Mesh:
    """Structured mesh of 9-node quads on a (s1, s2) grid.
    kind = 'polar': s1 = rho, s2 = theta, r = rho sin th, z = rho cos th.
    kind = 'rect' : s1 = r, s2 = z."""

    def __init__(self, s1, s2, kind):
        self.s1 = np.asarray(s1, float)
        self.s2 = np.asarray(s2, float)
        self.kind = kind
        self.n1 = len(s1)          # nodes along first direction
        self.n2 = len(s2)
        self.ne1 = (self.n1 - 1) // 2
        self.ne2 = (self.n2 - 1) // 2
        S1, S2 = np.meshgrid(self.s1, self.s2, indexing="xy")   # shape (n2, n1)
        if kind == "polar":
            self.r = (S1 * np.sin(S2)).ravel()
            self.z = (S1 * np.cos(S2)).ravel()
        else:
            self.r = S1.ravel()
            self.z = S2.ravel()
        self.r[np.abs(self.r) < 1e-14 * max(1.0, np.abs(self.s1).max())] = 0.0
        self.nn = self.n1 * self.n2
        # connectivity: node id = j*n1 + i (i along s1, j along s2)
        conn = []
        for e2 in range(self.ne2):
            for e1 in range(self.ne1):
                ids = []
                for b in range(3):
                    for a in range(3):
                        ids.append((2 * e2 + b) * self.n1 + (2 * e1 + a))
                conn.append(ids)
        self.conn = np.array(conn, dtype=np.int64)
        self.nel = len(conn)

    def node_s(self):
        S1, S2 = np.meshgrid(self.s1, self.s2, indexing="xy")
        return S1.ravel(), S2.ravel()


def grading_clamp_theta(q=2.5, a=0.25):
    """C1 mapping s->g(s) on [0,1]: power grading g = c (s/a)^q on [0,a]
    (toward the clamped cut at s=0), uniform on [a,1], c chosen for C1."""
    c = a / (q * (1 - a) + a)
    def g(s):
        s = np.asarray(s, float)
        return np.where(s < a, c * (s / a) ** q, c + (1 - c) * (s - a) / (1 - a))
    return g


def grading_both_faces(q=2.5):
    """Symmetric power grading toward both ends of [0,1]."""
    def g(s):
        s = np.asarray(s, float)
        return np.where(s <= 0.5, 0.5 * (2 * s) ** q, 1 - 0.5 * (2 * (1 - s)) ** q)
    return g


def hemisphere_mesh(R, h, nt, nm, theta0=0.0, theta1=math.pi / 2,
                    grading_theta=None, grading_rho=None):
    rho = grid_coords(nt, R - h / 2, R + h / 2, grading_rho)
    th = grid_coords(nm, theta0, theta1, grading_theta)
    return Mesh(rho, th, "polar")


# ----------------------------------------------------------------------------
# assembly
# ----------------------------------------------------------------------------
def elasticity_D(E, nu):
    lam = E * nu / ((1 + nu) * (1 - 2 * nu))
    mu = E / (2 * (1 + nu))
    D = np.zeros((6, 6))
    D[:3, :3] = lam
    D[0, 0] = D[1, 1] = D[2, 2] = lam + 2 * mu
    D[3, 3] = D[4, 4] = D[5, 5] = mu
    return D


def assemble(mesh, n, E, nu, rho_m, ng=4, geom="exact"):
    """Return full K (3nn x 3nn), M (3nn x 3nn) and the scalar mass-like
    matrix Ms (nn x nn) with Ms_ab = int rho N_a N_b r dr dz."""
    D = elasticity_D(E, nu)
    gx, gy, gw = gauss(ng)
    ngp = len(gw)
    Nq = np.zeros((ngp, 9)); dNx = np.zeros((ngp, 9)); dNy = np.zeros((ngp, 9))
    for g in range(ngp):
        Nq[g], dNx[g], dNy[g] = shape9(gx[g], gy[g])
    conn = mesh.conn
    nel = mesh.nel
    if geom == "exact" and mesh.kind == "polar":
        S1, S2 = mesh.node_s()
        # element corner values in (rho, theta)
        rho_a = S1[conn[:, 0]]; rho_b = S1[conn[:, 2]]
        th_a = S2[conn[:, 0]]; th_b = S2[conn[:, 6]]
        drho = (rho_b - rho_a) / 2; dth = (th_b - th_a) / 2
        rho_g = 0.5 * (rho_a + rho_b)[:, None] + drho[:, None] * gx[None, :]
        th_g = 0.5 * (th_a + th_b)[:, None] + dth[:, None] * gy[None, :]
        r_g = rho_g * np.sin(th_g)
        s_g = np.sin(th_g); c_g = np.cos(th_g)
        # d/drho = dN/dxi / drho ; d/dth = dN/deta / dth
        dNdrho = dNx[None, :, :] / drho[:, None, None]
        dNdth = dNy[None, :, :] / dth[:, None, None]
        # d/dr = sin th d/drho + cos th / rho d/dth ; d/dz = cos th d/drho - sin th/rho d/dth
        Nr = s_g[:, :, None] * dNdrho + (c_g / rho_g)[:, :, None] * dNdth
        Nz = c_g[:, :, None] * dNdrho - (s_g / rho_g)[:, :, None] * dNdth
        detJ = rho_g * (drho * dth)[:, None]          # dr dz = rho drho dth
    else:
        xr = mesh.r[conn]; xz = mesh.z[conn]           # (nel, 9)
        r_g = xr @ Nq.T                                # (nel, ngp)
        J11 = xr @ dNx.T; J12 = xz @ dNx.T             # dr/dxi, dz/dxi
        J21 = xr @ dNy.T; J22 = xz @ dNy.T             # dr/deta, dz/deta
        detJ = J11 * J22 - J12 * J21
        # [N_r; N_z] = J^{-1} [N_xi; N_eta], J = [[J11,J12],[J21,J22]]
        Nr = (J22[:, :, None] * dNx[None] - J12[:, :, None] * dNy[None]) / detJ[:, :, None]
        Nz = (-J21[:, :, None] * dNx[None] + J11[:, :, None] * dNy[None]) / detJ[:, :, None]
        if not (np.all(detJ > 0) or np.all(detJ < 0)):
            raise ValueError("inverted element")
        detJ = np.abs(detJ)
    if np.any(detJ <= 0) or np.any(r_g <= 0):
        raise ValueError("non-positive Jacobian or radius at a Gauss point")
    wt = gw[None, :] * r_g * detJ                     # (nel, ngp)
    N = np.broadcast_to(Nq[None], (nel, ngp, 9))
    Nor = N / r_g[:, :, None]
    B = np.zeros((nel, ngp, 6, 27))
    B[:, :, 0, 0::3] = Nr
    B[:, :, 1, 0::3] = Nor
    B[:, :, 1, 1::3] = n * Nor
    B[:, :, 2, 2::3] = Nz
    B[:, :, 3, 0::3] = Nz
    B[:, :, 3, 2::3] = Nr
    B[:, :, 4, 0::3] = -n * Nor
    B[:, :, 4, 1::3] = Nr - Nor
    B[:, :, 5, 1::3] = Nz
    B[:, :, 5, 2::3] = -n * Nor
    DB = np.einsum("ij,egjk->egik", D, B, optimize=True) * wt[:, :, None, None]
    Ke = np.einsum("egik,egil->ekl", B, DB, optimize=True)
    Mse = rho_m * np.einsum("eg,ga,gb->eab", wt, Nq, Nq)   # (nel, 9, 9)
    # scatter
    dofs = (3 * conn[:, :, None] + np.arange(3)[None, None, :]).reshape(nel, 27)
    I = np.repeat(dofs, 27, axis=1).ravel()
    J = np.tile(dofs, (1, 27)).ravel()
    ndof = 3 * mesh.nn
    K = sp.coo_matrix((Ke.ravel(), (I, J)), shape=(ndof, ndof)).tocsr()
    Is = np.repeat(conn, 9, axis=1).ravel()
    Js = np.tile(conn, (1, 9)).ravel()
    Ms = sp.coo_matrix((Mse.ravel(), (Is, Js)), shape=(mesh.nn, mesh.nn)).tocsr()
    M = sp.kron(Ms, sp.identity(3), format="csr")
    K = 0.5 * (K + K.T)
    return K, M, Ms


def constraint_T(mesh, n, clamp_s2=None, axis_tol=1e-12):
    """Build transformation u_full = T q implementing axis regularity and clamp.
    clamp_s2: value of the second mesh coordinate (theta) at which all dofs
    are fixed (clamped cut), or None."""
    nn = mesh.nn
    S1, S2 = mesh.node_s()
    scale = max(np.abs(mesh.r).max(), np.abs(mesh.z).max())
    on_axis = np.abs(mesh.r) <= axis_tol * scale
    clamped = np.zeros(nn, bool)
    if clamp_s2 is not None:
        clamped = np.abs(S2 - clamp_s2) <= 1e-12 * max(1.0, abs(clamp_s2))
    rows, cols, vals = [], [], []
    q = 0
    for a in range(nn):
        dU, dV, dW = 3 * a, 3 * a + 1, 3 * a + 2
        if clamped[a]:
            continue
        if on_axis[a]:
            if n == 0:
                rows += [dW]; cols += [q]; vals += [1.0]; q += 1
            elif n == 1:
                rows += [dU, dV]; cols += [q, q]; vals += [1.0, -1.0]; q += 1
            else:
                pass
            continue
        for d in (dU, dV, dW):
            rows.append(d); cols.append(q); vals.append(1.0); q += 1
    T = sp.coo_matrix((vals, (rows, cols)), shape=(3 * nn, q)).tocsr()
    return T


def solve_modes(K, M, T, k=6, sigma=None):
    Kr = (T.T @ K @ T).tocsc()
    Mr = (T.T @ M @ T).tocsc()
    if sigma is None:
        # negative shift (K - sigma M is SPD); scale from a Rayleigh quotient
        d = Kr.diagonal() / Mr.diagonal()
        sigma = -1e-4 * np.median(d)
    lu = spla.splu((Kr - sigma * Mr).tocsc(), permc_spec="MMD_AT_PLUS_A",
                   diag_pivot_thresh=0.0, options=dict(SymmetricMode=True))
    op = spla.LinearOperator(Kr.shape, matvec=lu.solve, dtype=float)
    vals, vecs = spla.eigsh(Kr, k=k, M=Mr, sigma=sigma, OPinv=op, which="LM", mode="normal")
    idx = np.argsort(vals)
    vals = vals[idx]; vecs = vecs[:, idx]
    return vals, T @ vecs, Kr.shape[0]


def freq_from_eig(lam):
    return np.sign(lam) * np.sqrt(np.abs(lam)) / (2 * math.pi)


def bryan_factor(x, Ms, n):
    """K = 2 int rho U V dV / (n int rho (U^2+V^2+W^2) dV) with
    u_r = U cos n phi, u_phi = V sin n phi (phi-integration factors cancel)."""
    U = x[0::3]; V = x[1::3]; W = x[2::3]
    num = 2.0 * (U @ (Ms @ V))
    den = n * (U @ (Ms @ U) + V @ (Ms @ V) + W @ (Ms @ W))
    return num / den


def run_hemisphere(n=2, R=0.015, h=0.001, E=76.7e9, nu=0.17, rho=2200.0,
                   nt=2, nm=32, theta0=0.0, clamp=None, k=6, ng=4, geom="exact",
                   grading_theta=None, grading_rho=None):
    """Return dict with frequencies (Hz), dofs, Bryan factor of each mode."""
    t0 = time.time()
    mesh = hemisphere_mesh(R, h, nt, nm, theta0=theta0, grading_theta=grading_theta,
                           grading_rho=grading_rho)
    K, M, Ms = assemble(mesh, n, E, nu, rho, ng=ng, geom=geom)
    if clamp is None:
        clamp = theta0 > 0
    T = constraint_T(mesh, n, clamp_s2=theta0 if clamp else None)
    # shift: a fraction of the Rayleigh inextensional estimate, so that the
    # wanted lowest modes are well separated in the shift-inverted spectrum
    f_est = rayleigh_inextensional(R, h, E, nu, rho)
    sigma = -(2 * math.pi * 0.5 * f_est) ** 2
    lam, X, ndof = solve_modes(K, M, T, k=k, sigma=sigma)
    f = freq_from_eig(lam)
    Kb = [bryan_factor(X[:, i], Ms, n) if n > 0 else float("nan") for i in range(X.shape[1])]
    # rim (theta = pi/2, mid-surface) displacement characterisation of mode 0
    S1, S2 = mesh.node_s()
    x0 = X[:, 0]
    rim = np.argmin(np.abs(S2 - math.pi / 2) + np.abs(S1 - R))
    return dict(freqs=f.tolist(), ndof=int(ndof), bryan=[float(v) for v in Kb],
                rim_UVW=[float(x0[3 * rim]), float(x0[3 * rim + 1]), float(x0[3 * rim + 2])],
                time=time.time() - t0, mesh=[nt, nm])


def rayleigh_inextensional(R, h, E, nu, rho, n=2):
    assert n == 2
    Lam = 21.0 / (120.0 * math.log(2.0) - 74.0)
    return math.sqrt(Lam * E * h ** 2 / ((1 + nu) * rho * R ** 4)) / (2 * math.pi)


# ----------------------------------------------------------------------------
# Richardson extrapolation
# ----------------------------------------------------------------------------
def richardson(vals, ratio=2.0, p_theory=None):
    """vals: sequence on meshes refined by `ratio` each step (coarse->fine).
    Uses the last three values for the observed order p and the extrapolated
    value; error estimate = max(|f_ext - f_finest|, |f_ext - f_ext(previous
    triplet)|) (the latter when >= 4 meshes)."""
    v = np.asarray(vals, float)
    out = {}
    def tri(a, b, c):
        d1, d2 = b - a, c - b
        if d2 == 0 or d1 == 0 or d1 * d2 <= 0:
            return float("nan"), c
        p = math.log(abs(d1 / d2)) / math.log(ratio)
        ext = c + d2 / (ratio ** p - 1)
        return p, ext
    if len(v) >= 3:
        p, ext = tri(*v[-3:])
        out["p_obs"] = p
        out["extrapolated"] = ext
        err = abs(ext - v[-1])
        orders = [tri(*v[i:i + 3])[0] for i in range(len(v) - 2)]
        out["p_obs_sequence"] = orders
        if len(v) >= 4:
            p2, ext2 = tri(*v[-4:-1])
            if not math.isnan(p2):
                err = max(err, abs(ext - ext2))
        if p_theory is not None:
            ext_t = v[-1] + (v[-1] - v[-2]) / (ratio ** p_theory - 1)
            out["extrapolated_p_theory"] = ext_t
            err = max(err, abs(ext - ext_t))
        if math.isnan(p):
            # non-monotone: fall back to finest value, error = last difference
            out["extrapolated"] = v[-1]
            err = abs(v[-1] - v[-2])
        out["error_estimate"] = err
    return out


if __name__ == "__main__":
    import argparse
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=2)
    ap.add_argument("--R", type=float, default=0.015)
    ap.add_argument("--h", type=float, default=0.001)
    ap.add_argument("--nt", type=int, default=2)
    ap.add_argument("--nm", type=int, default=32)
    ap.add_argument("--theta0", type=float, default=0.0, help="deg")
    ap.add_argument("--geom", default="exact")
    ap.add_argument("--ng", type=int, default=4)
    ap.add_argument("--k", type=int, default=6)
    a = ap.parse_args()
    res = run_hemisphere(n=a.n, R=a.R, h=a.h, nt=a.nt, nm=a.nm,
                         theta0=math.radians(a.theta0), geom=a.geom, ng=a.ng, k=a.k)
    print(res)
