"""Williams corner exponents (plane strain) for a wedge 0<=t<=w:
clamped at t=0, traction free at t=w (and checks: free-free).
u ~ r^lam; stresses ~ r^(lam-1).  Barber-type Airy solution."""
import numpy as np
from scipy.optimize import brentq
def rows(lam, kap, t, kind):
    a, b = lam + 1, lam - 1
    # unknowns: A (cos a t), C (cos b t), A2 (sin a t), C2 (sin b t) in phi = r^(lam+1) F
    if kind == "traction":
        # F and F' zero
        F = [np.cos(a*t), np.cos(b*t), np.sin(a*t), np.sin(b*t)]
        dF = [-a*np.sin(a*t), -b*np.sin(b*t), a*np.cos(a*t), b*np.cos(b*t)]
        return [F, dF]
    else:  # displacement zero
        ur = [-(lam+1)*np.cos(a*t), (kap-lam)*np.cos(b*t), -(lam+1)*np.sin(a*t), (kap-lam)*np.sin(b*t)]
        ut = [(lam+1)*np.sin(a*t), (kap+lam)*np.sin(b*t), -(lam+1)*np.cos(a*t), -(kap+lam)*np.cos(b*t)]
        return [ur, ut]
def det(lam, nu, w, k0, k1):
    kap = 3 - 4*nu
    M = np.array(rows(lam, kap, 0.0, k0) + rows(lam, kap, w, k1))
    return np.linalg.det(M)
def roots(nu, w, k0, k1, lo=0.01, hi=3.0, N=3000):
    x = np.linspace(lo, hi, N); y = [det(v, nu, w, k0, k1) for v in x]
    out = []
    for i in range(N-1):
        if y[i]*y[i+1] < 0:
            out.append(brentq(det, x[i], x[i+1], args=(nu, w, k0, k1)))
    return out
if __name__ == "__main__":
    print("free-free half plane (expect 1,2,..):", roots(0.3, np.pi, "traction", "traction"))
    print("free-free crack (expect 0.5,1,1.5..):", roots(0.3, 2*np.pi, "traction", "traction"))
    print("clamped-clamped crack (expect 0.5,1,..):", roots(0.3, 2*np.pi, "disp", "disp"))
    print("free-free 90deg:", roots(0.17, np.pi/2, "traction", "traction"))
    print("clamped-free 90deg nu=0.17:", roots(0.17, np.pi/2, "disp", "traction"))
    print("clamped-free 90deg nu=0.3:", roots(0.3, np.pi/2, "disp", "traction"))
