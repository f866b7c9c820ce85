# Generates reference/three_d.json: run `python3 axisymmetric_3d.py N THETA0_DEG R_OVER_H` (numpy, scipy).
# Default resonator (R = 15 mm, E = 76.7 GPa, nu = 0.17, rho = 2200 kg/m^3); meshes 40x2, 80x3, 120x4 elements
# (theta x thickness); the finest value is the reference, the change from the previous mesh its error estimate.
# Independent 3-D check: axisymmetric (harmonic n) linear elasticity of a hemispherical shell,
# 9-node Lagrange quads in (rho, theta) mapped exactly to (r, z), 4x4 Gauss, free rim and faces,
# closed pole (displacements zero on the axis for n >= 2) or clamped cut at theta0.
import numpy as np, scipy.sparse as sp, scipy.sparse.linalg as sla, sys
def solve(R=0.015, h=0.001, E=76.7e9, nu=0.17, rho=2200.0, n=2, th0=0.0, Nt=60, Nr=4):
    lam = E*nu/((1+nu)*(1-2*nu)); mu = E/(2*(1+nu))
    D = np.zeros((6,6)); D[:3,:3] = lam; D[[0,1,2],[0,1,2]] += 2*mu; D[3,3]=D[4,4]=D[5,5]=mu
    nt, nr = 2*Nt+1, 2*Nr+1
    ths = np.linspace(th0, np.pi/2, nt); rs = np.linspace(R-h/2, R+h/2, nr)
    idx = lambda i, j: i*nr + j
    ndof = 3*nt*nr
    g, w = np.polynomial.legendre.leggauss(4)
    def sh(x):  # 1-D quadratic Lagrange on [-1,1] nodes -1,0,1
        return np.array([x*(x-1)/2, 1-x*x, x*(x+1)/2]), np.array([x-0.5, -2*x, x+0.5])
    rows, cols, kv, mv = [], [], [], []
    for ei in range(Nt):
        for ej in range(Nr):
            nodes = [idx(2*ei+a, 2*ej+b) for a in range(3) for b in range(3)]
            t_a, t_b = ths[2*ei], ths[2*ei+2]; r_a, r_b = rs[2*ej], rs[2*ej+2]
            Ke = np.zeros((27,27)); Me = np.zeros((27,27))
            for xi, wx in zip(g, w):
                for et, wy in zip(g, w):
                    Nx, dNx = sh(xi); Ny, dNy = sh(et)
                    N = np.outer(Nx, Ny).ravel()
                    th = t_a + (t_b-t_a)*(xi+1)/2; rr = r_a + (r_b-r_a)*(et+1)/2
                    dth = (t_b-t_a)/2; drr = (r_b-r_a)/2
                    # derivatives wrt (theta, rho)
                    dN_th = np.outer(dNx, Ny).ravel()/dth; dN_rho = np.outer(Nx, dNy).ravel()/drr
                    r = rr*np.sin(th); z = rr*np.cos(th)
                    # d/dr, d/dz from d/drho, d/dtheta: r = rho sin, z = rho cos
                    # [d/drho; d/dth] = J [d/dr; d/dz], J = [[sin, cos],[rho cos, -rho sin]]
                    J = np.array([[np.sin(th), np.cos(th)], [rr*np.cos(th), -rr*np.sin(th)]])
                    Ji = np.linalg.inv(J); detJ = abs(np.linalg.det(J))
                    dN_r = Ji[0,0]*dN_rho + Ji[0,1]*dN_th; dN_z = Ji[1,0]*dN_rho + Ji[1,1]*dN_th
                    B = np.zeros((6,27))
                    # dof order per node: Ur, Uphi, Uz
                    B[0,0::3] = dN_r
                    B[1,0::3] = N/r; B[1,1::3] = n*N/r
                    B[2,2::3] = dN_z
                    B[3,0::3] = -n*N/r; B[3,1::3] = dN_r - N/r          # gamma_r phi
                    B[4,1::3] = dN_z; B[4,2::3] = -n*N/r                # gamma_phi z
                    B[5,0::3] = dN_z; B[5,2::3] = dN_r                  # gamma_r z
                    dv = np.pi*r*detJ*drr*dth*wx*wy
                    Ke += B.T @ D @ B * dv
                    Nm = np.zeros((3,27)); Nm[0,0::3]=N; Nm[1,1::3]=N; Nm[2,2::3]=N
                    Me += rho*Nm.T @ Nm * dv
            dofs = np.array([[3*k, 3*k+1, 3*k+2] for k in nodes]).ravel()
            rows.append(np.repeat(dofs, 27)); cols.append(np.tile(dofs, 27)); kv.append(Ke.ravel()); mv.append(Me.ravel())
    rows = np.concatenate(rows); cols = np.concatenate(cols)
    K = sp.csr_matrix((np.concatenate(kv), (rows, cols)), shape=(ndof, ndof))
    M = sp.csr_matrix((np.concatenate(mv), (rows, cols)), shape=(ndof, ndof))
    fixed = [3*idx(0, j)+c for j in range(nr) for c in range(3)]  # axis (closed pole) or clamped cut
    free = np.setdiff1d(np.arange(ndof), fixed)
    K = K[free][:, free]; M = M[free][:, free]
    vals = sla.eigsh(K, k=3, M=M, sigma=0, which='LM', return_eigenvectors=False)
    return np.sqrt(np.sort(vals)[0])/(2*np.pi)
if __name__ == '__main__':
    n = int(sys.argv[1]); th0 = float(sys.argv[2]); rh = float(sys.argv[3])
    for Nt, Nr in [(40, 2), (80, 3), (120, 4)]:
        print(n, th0, rh, Nt, Nr, "%.6f" % solve(h=0.015/rh, n=n, th0=np.radians(th0), Nt=Nt, Nr=Nr), flush=True)
