#!/usr/bin/env python3
"""
Independent reference data for the `hrg` Rust crate (hemispherical resonator gyroscope).

Second derivation route, written independently of the Rust code:
  * kinematics done directly in theta with sympy trig functions (no t = tan(theta/2)
    substitution anywhere);
  * kinetic energy built from explicit Cartesian vectors e1, e2, m and z, phi-integrated
    exactly by Fourier coefficient extraction (cos k phi -> (z^k + z^-k)/2, keep z^0);
  * Lagrange's equations obtained with sympy on the phi-integrated energy densities;
  * every theta-integral evaluated numerically with mpmath.quad (tanh-sinh) directly in
    theta, at 40 working digits;
  * exact closed forms with sympy after the substitution x = cos(theta)
    (dtheta = -dx/sin(theta)); every integrand turns out to be rational in x.  The exact
    values are checked against the mpmath quadratures.

Run:  python3 derive_reference.py      (writes reference.json next to this file)
Requires: sympy, mpmath.  Not needed to build or test the Rust crate.
"""
import json
import os
import random
import sys
import time

import mpmath as mp
import sympy as sp

mp.mp.dps = 40
SIG = 25  # significant digits in the JSON strings

th, ph = sp.symbols('theta phi', real=True)
R, h, E, nu, rho0, eps = sp.symbols('R h E nu rho0 epsilon', positive=True)
p, q, pd, qd, Om = sp.symbols('p q pd qd Omega', real=True)
# opaque symbols used while integrating over phi (theta-dependent quantities)
st, ct, Us, Vs, Ws = sp.symbols('st ct Us Vs Ws', real=True)
zz = sp.Symbol('zz')  # z = exp(i phi) for Fourier extraction
# symbols for the exact rewrite in x = cos(theta), s = sin(theta)
xs, ss = sp.symbols('x s', real=True)

D = E * h**3 / (12 * (1 - nu**2))


def nstr(v):
    v = mp.mpf(v)
    if v == 0:
        return "0"
    return mp.nstr(v, SIG, strip_zeros=False, min_fixed=-5, max_fixed=5)


# ---------------------------------------------------------------------------
# phi integration helpers
# ---------------------------------------------------------------------------
def _trig_to_z(expr):
    def is_phi_trig(e):
        return isinstance(e, (sp.cos, sp.sin)) and e.args[0].has(ph)

    def to_z(e):
        k = sp.simplify(e.args[0] / ph)
        assert k.is_integer, e
        k = int(k)
        if isinstance(e, sp.cos):
            return (zz**k + zz**(-k)) / 2
        return (zz**k - zz**(-k)) / (2 * sp.I)

    return expr.replace(is_phi_trig, to_z)


def phi_integral(expr, M=64):
    """Exact int_0^{2 pi} expr dphi for expr a polynomial in cos(k phi), sin(k phi)
    whose other factors are phi-free (opaque) symbols."""
    ez = sp.expand(_trig_to_z(expr) * zz**M)
    poly = sp.Poly(ez, zz)
    c0 = poly.coeff_monomial(zz**M)
    return sp.expand(2 * sp.pi * c0)


# ---------------------------------------------------------------------------
# exact algebra in (x, s) = (cos theta, sin theta), for zero tests and integration
# ---------------------------------------------------------------------------
def to_xs(expr):
    e = expr.subs(sp.tan(th / 2), sp.sin(th) / (1 + sp.cos(th)))
    e = e.subs({sp.sin(th): ss, sp.cos(th): xs})
    assert not e.has(th), e
    return sp.together(e)


def reduce_xs(poly_expr):
    """Reduce a polynomial in s, x modulo s^2 + x^2 - 1 -> (a(x), b(x)) with a + b s."""
    P = sp.Poly(sp.expand(poly_expr), ss)
    a = 0
    b = 0
    for (k,), c in P.terms():
        base = (1 - xs**2)**(k // 2)
        if k % 2 == 0:
            a += c * base
        else:
            b += c * base
    return sp.expand(a), sp.expand(b)


def exact_is_zero(expr):
    num, den = sp.fraction(to_xs(expr))
    a, b = reduce_xs(num)
    return a == 0 and b == 0


def numeric_is_zero(expr, trials=6):
    f = sp.lambdify(th, expr, 'mpmath')
    rnd = random.Random(12345)
    worst = mp.mpf(0)
    for _ in range(trials):
        t = mp.mpf(rnd.uniform(0.05, 1.55))
        worst = max(worst, abs(f(t)))
    return worst


def theta_integrand_in_x(f):
    """g(x) with int_{th0}^{pi/2} f dtheta = int_0^{cos th0} g(x) dx."""
    g = to_xs(f / sp.sin(th))
    g = sp.cancel(g.subs(ss, sp.sqrt(1 - xs**2)))
    assert g.is_rational_function(xs), g
    return g


_exact_cache = {}


def exact_integral(f, x_upper):
    key = (sp.srepr(f), sp.srepr(x_upper))
    if key in _exact_cache:
        return _exact_cache[key]
    g = theta_integrand_in_x(f)
    F = sp.integrate(sp.apart(g, xs), xs)
    val = tidy(F.subs(xs, x_upper) - F.subs(xs, 0))
    _exact_cache[key] = val
    return val


def tidy(expr):
    """Canonical-ish closed form: logs expanded (log(1048576) -> 20*log(2)), then the
    expression is put over a common denominator treating logs and trig values of
    numbers as independent symbols."""
    e = sp.expand_log(sp.expand(expr), force=True)
    atoms = sorted(e.atoms(sp.log, sp.cos, sp.sin), key=sp.default_sort_key)
    syms = [sp.Dummy('a%d' % i) for i in range(len(atoms))]
    fwd = dict(zip(atoms, syms))
    e2 = sp.factor(sp.cancel(e.xreplace(fwd)))
    return e2.xreplace(dict(zip(syms, atoms)))


def numeric_integral(f, th0):
    fl = sp.lambdify(th, f, 'mpmath')
    a = mp.mpf(th0)
    b = mp.pi / 2
    val, err = mp.quad(fl, [a, (a + b) / 2, b], error=True)
    return val, err


# ---------------------------------------------------------------------------
# kinematics and energies for mode n
# ---------------------------------------------------------------------------
def mode_shapes(n):
    tn = sp.tan(th / 2)**n
    U = sp.sin(th) * tn
    V = sp.sin(th) * tn
    W = -(n + sp.cos(th)) * tn
    return U, V, W


def strains(n):
    U, V, W = mode_shapes(n)
    Cn, Sn = sp.cos(n * ph), sp.sin(n * ph)
    u = U * (p * Cn + q * Sn)
    v = V * (p * Sn - q * Cn)
    w = W * (p * Cn + q * Sn)
    A = R
    B = R * sp.sin(th)
    R1 = R2 = R
    da = lambda f: sp.diff(f, th)
    db = lambda f: sp.diff(f, ph)
    eps_a = da(u) / A + v / (A * B) * db(A) + w / R1
    eps_b = db(v) / B + u / (A * B) * da(B) + w / R2
    gam = (A / B) * db(u / A) + (B / A) * da(v / B)
    beta_a = u / R1 - da(w) / A
    beta_b = v / R2 - db(w) / B
    kap1 = da(beta_a) / A + beta_b / (A * B) * db(A)
    kap2 = db(beta_b) / B + beta_a / (A * B) * da(B)
    tau = (A / B) * db(beta_a / A) + (B / A) * da(beta_b / B)
    return dict(eps_a=eps_a, eps_b=eps_b, gam=gam, kap1=kap1, kap2=kap2, chi=tau / 2)


def lin_decomp(X, n):
    """X linear in p,q and in cos(n phi), sin(n phi): {(var, trig): coeff(theta)}."""
    C, S = sp.Symbol('Cn'), sp.Symbol('Sn')
    out = {}
    for var in (p, q):
        d = sp.diff(X, var).subs({sp.cos(n * ph): C, sp.sin(n * ph): S})
        assert not d.has(ph), d
        assert sp.simplify(d.subs({C: 0, S: 0})) == 0
        out[(var, 'C')] = d.subs({C: 1, S: 0})
        out[(var, 'S')] = d.subs({C: 0, S: 1})
    return out


def phi_avg_product(X, Y):
    """int_0^{2pi} X*Y dphi for two lin_decomp dicts; returns polynomial in p, q."""
    avg = {('C', 'C'): sp.pi, ('S', 'S'): sp.pi, ('C', 'S'): 0, ('S', 'C'): 0}
    tot = 0
    for (v1, t1), c1 in X.items():
        for (v2, t2), c2 in Y.items():
            a = avg[(t1, t2)]
            if a != 0:
                tot += a * c1 * c2 * v1 * v2
    return tot


def bending(n, S_):
    k1 = lin_decomp(S_['kap1'], n)
    k2 = lin_decomp(S_['kap2'], n)
    ch = lin_decomp(S_['chi'], n)
    dens = (phi_avg_product(k1, k1) + phi_avg_product(k2, k2)
            + 2 * nu * phi_avg_product(k1, k2) + 2 * (1 - nu) * phi_avg_product(ch, ch))
    # Pi = int dtheta [ D/2 * dens * R^2 sin(theta) ]
    Pi_dens = D / 2 * dens * R**2 * sp.sin(th)
    return Pi_dens, k1, k2, ch


def kinetic_density(n, with_eps=True):
    """phi-integrated kinetic-energy theta-density, divided by (rho0 h R^2), in opaque
    symbols st, ct, Us, Vs, Ws.  T = rho0 h R^2 int dtheta [this]."""
    cph, sph = sp.cos(ph), sp.sin(ph)
    e1 = sp.Matrix([ct * cph, ct * sph, -st])
    e2 = sp.Matrix([-sph, cph, 0])
    m = sp.Matrix([st * cph, st * sph, ct])
    zax = sp.Matrix([0, 0, 1])
    Cn, Sn = sp.cos(n * ph), sp.sin(n * ph)
    # displacement and its time derivative (p, q -> pd, qd)
    u = Us * (p * Cn + q * Sn)
    v = Vs * (p * Sn - q * Cn)
    w = Ws * (p * Cn + q * Sn)
    s = u * e1 + v * e2 + w * m
    sdot = s.subs({p: pd, q: qd}, simultaneous=True)
    r = R * m
    vel = sdot + Om * zax.cross(r + s)
    dens_rho = (1 + eps * sp.cos(2 * n * ph)) if with_eps else 1
    integrand = sp.Rational(1, 2) * dens_rho * vel.dot(vel) * st  # * rho0 h R^2 dtheta dphi
    return phi_integral(integrand, M=8 * n + 8)


def subs_theta(expr, n):
    U, V, W = mode_shapes(n)
    return expr.subs({Us: U, Vs: V, Ws: W, st: sp.sin(th), ct: sp.cos(th)})


def lagrange(Tdens, Pidens):
    """Euler-Lagrange expressions (for p and q) of L = T - Pi, densities in theta.
    Returns dict of coefficient densities per equation."""
    t = sp.Symbol('t')
    P, Q, W_ = sp.Function('P')(t), sp.Function('Q')(t), sp.Function('Omg')(t)
    rep = {p: P, q: Q, pd: P.diff(t), qd: Q.diff(t), Om: W_}
    L = (Tdens - Pidens).subs(rep, simultaneous=True)
    eqs = {}
    for name, X in (('p', P), ('q', Q)):
        el = sp.diff(sp.diff(L, X.diff(t)), t) - sp.diff(L, X)
        el = sp.expand(el)
        # replace derivatives by plain symbols to read coefficients
        P2, Q2, Pd, Qd, Wd = sp.symbols('P2 Q2 Pd Qd Wd')
        Ps, Qs, Ws_ = sp.symbols('Ps Qs Wsym')
        el = el.subs({P.diff(t, 2): P2, Q.diff(t, 2): Q2}).subs(
            {P.diff(t): Pd, Q.diff(t): Qd, W_.diff(t): Wd}).subs({P: Ps, Q: Qs, W_: Ws_})
        poly = sp.Poly(el, P2, Q2, Pd, Qd, Wd, Ps, Qs, Ws_)
        names = {P2: "p''", Q2: "q''", Pd: "p'", Qd: "q'", Wd: "Omega'", Ps: "p",
                 Qs: "q", Ws_: "Omega"}
        coeffs = {}
        for mon, c in poly.terms():
            label = "*".join(
                (names[g] if e == 1 else f"{names[g]}^{e}")
                for g, e in zip(poly.gens, mon) if e)
            coeffs[label or "1"] = c
        eqs[name] = coeffs
    return eqs


# ---------------------------------------------------------------------------
def main():
    t_start = time.time()
    cases = []
    ring = []
    ln2 = sp.log(2)
    anchors = {
        "K_n2": (48 * ln2 - 32) / (60 * ln2 - 37),
        "Lambda_n2": 21 / (120 * ln2 - 74),
        "c_split_n2": (12 * ln2 - 5) / (2 * (60 * ln2 - 37)),
        "I_m_n2": 20 * ln2 - sp.Rational(37, 3),
        "int_tan4_over_sin3": sp.Rational(7, 24),
        "int_sin3_tan4": 8 * ln2 - sp.Rational(16, 3),
    }
    anchor_check = {}

    for n in range(2, 7):
        print(f"n = {n}", file=sys.stderr)
        U, V, W = mode_shapes(n)
        S_ = strains(n)
        # --- membrane strains vanish (exact zero test in (cos, sin) + numeric spot check)
        membrane = {}
        for key in ('eps_a', 'eps_b', 'gam'):
            ex = sp.diff(S_[key], p), sp.diff(S_[key], q)
            ok = all(exact_is_zero(e.subs(ph, phv)) for e in ex
                     for phv in (0, sp.pi / (2 * n), sp.Rational(1, 3)))
            numw = max(numeric_is_zero((S_[key] * R).subs({p: 1, q: sp.Rational(7, 10), ph: sp.Rational(2, 5), R: 1})),
                       numeric_is_zero((S_[key] * R).subs({p: sp.Rational(-3, 10), q: sp.Rational(11, 10), ph: sp.Rational(13, 10), R: 1})))
            membrane[key] = {"exact_zero": bool(ok), "max_abs_numeric": nstr(numw)}
        # --- bending
        Pi_dens, k1, k2, ch = bending(n, S_)
        # curvature / twist shapes (coefficient of p cos n phi in R^2 kap1, etc.)
        K1 = k1[(p, 'C')] * R**2
        K2 = k2[(p, 'C')] * R**2
        X1 = ch[(q, 'C')] * R**2
        Xp = ch[(p, 'S')] * R**2
        shape_ref = n * (n**2 - 1) * sp.tan(th / 2)**n / sp.sin(th)**2
        curv = {
            "R2_kap1_coeff_of_p_cos": exact_is_zero(K1 - shape_ref),
            "kap2_equals_minus_kap1": exact_is_zero(K1 + K2) and exact_is_zero(
                k1[(q, 'S')] + k2[(q, 'S')]),
            "R2_chi_coeff_of_p_sin_is_minus": exact_is_zero(Xp + shape_ref),
            "R2_chi_coeff_of_q_cos_is_plus": exact_is_zero(X1 - shape_ref),
        }
        # Pi = k/2 (p^2+q^2): k-density
        Pi_poly = sp.Poly(sp.expand(Pi_dens), p, q)
        kpp = 2 * Pi_poly.coeff_monomial(p**2)
        kqq = 2 * Pi_poly.coeff_monomial(q**2)
        kpq = Pi_poly.coeff_monomial(p * q)
        pref = D * (1 - nu) * sp.pi / R**2
        stiff_dens = kpp / pref
        stiff_ref = 4 * n**2 * (n**2 - 1)**2 * sp.tan(th / 2)**(2 * n) / sp.sin(th)**3
        stiff_matches = exact_is_zero(stiff_dens - stiff_ref)
        assert exact_is_zero((kqq - kpp) / pref) and exact_is_zero(kpq / pref)

        # --- kinetic energy
        Td_opaque = kinetic_density(n)
        Tpoly = sp.Poly(Td_opaque, pd, qd, p, q, Om, eps)

        def tc(mon):  # coefficient density (theta) of a monomial in T/(rho0 h R^2)
            return subs_theta(Tpoly.coeff_monomial(mon), n)

        dens = {
            "m": 2 * tc(pd**2),
            "m_qq": 2 * tc(qd**2),
            "m_pq": tc(pd * qd),
            "m_pp_eps": 2 * tc(pd**2 * eps),
            "m_qq_eps": 2 * tc(qd**2 * eps),
            "m_pq_eps": tc(pd * qd * eps),
            "G": tc(Om * pd * q),
            "G_qdp": tc(Om * qd * p),
            "G_pdp": tc(Om * pd * p),
            "G_qdq": tc(Om * qd * q),
            "G_eps": tc(Om * pd * q * eps),
            "cf_pp": 2 * tc(Om**2 * p**2),
            "cf_qq": 2 * tc(Om**2 * q**2),
            "cf_pq": tc(Om**2 * p * q),
            "cf_pp_eps": 2 * tc(Om**2 * p**2 * eps),
            "cf_qq_eps": 2 * tc(Om**2 * q**2 * eps),
            "lin_Om2_p": tc(Om**2 * p), "lin_Om2_q": tc(Om**2 * q),
            "lin_Om_pd": tc(Om * pd), "lin_Om_qd": tc(Om * qd),
            "lin_Om2_p_eps": tc(Om**2 * p * eps), "lin_Om2_q_eps": tc(Om**2 * q * eps),
            "lin_Om_pd_eps": tc(Om * pd * eps), "lin_Om_qd_eps": tc(Om * qd * eps),
            "const_Om2": 2 * tc(Om**2),
        }
        # structural checks (exact, identically in theta)
        struct = {
            "m_qq_equals_m": exact_is_zero(dens["m_qq"] - dens["m"]),
            "m_pq_zero": exact_is_zero(dens["m_pq"]) if dens["m_pq"] != 0 else True,
            "G_antisymmetric": exact_is_zero(dens["G_qdp"] + dens["G"]),
            "G_pdp_G_qdq_zero": dens["G_pdp"] == 0 and dens["G_qdq"] == 0,
            "coriolis_unaffected_by_eps": dens["G_eps"] == 0,
            "centrifugal_pq_zero": dens["cf_pq"] == 0,
            "terms_linear_in_p_q_vanish": all(dens[k] == 0 for k in dens if k.startswith("lin_")),
        }
        # named theta-densities
        I_m_d = (U**2 + V**2 + W**2) * sp.sin(th)
        J_d = (U**2 + W**2 - V**2) * sp.sin(th)
        gyro_d = V * (U * sp.cos(th) + W * sp.sin(th)) * sp.sin(th)
        cf_d = ((U * sp.cos(th) + W * sp.sin(th))**2 + V**2) * sp.sin(th)
        struct.update({
            "m_density_is_pi_I_m": exact_is_zero(dens["m"] - sp.pi * I_m_d),
            "G_density_is_2pi_gyro": exact_is_zero(dens["G"] - 2 * sp.pi * gyro_d),
            "m_pp_eps_is_pi_J_over_2": exact_is_zero(dens["m_pp_eps"] - sp.pi * J_d / 2),
            "m_qq_eps_is_minus_pi_J_over_2": exact_is_zero(dens["m_qq_eps"] + sp.pi * J_d / 2),
            "m_pq_eps_zero": dens["m_pq_eps"] == 0,
            "centrifugal_density_is_pi_Ic_R2": exact_is_zero(dens["cf_pp"] - sp.pi * cf_d),
            "stiffness_density_is_4n2(n2-1)2_tan2n_over_sin3": stiff_matches,
        })
        # --- Lagrange equations (densities; theta-integration commutes)
        Tfull = Td_opaque.subs(eps, 0)
        Tfull_theta = subs_theta(Tfull, n)
        eqs = lagrange(Tfull_theta, Pi_dens / (rho0 * h * R**2))
        ep = eqs['p']
        eq_q = eqs['q']

        named = {
            "I_m": I_m_d,
            "J": J_d,
            "gyro_integral": gyro_d,
            "stiffness_integral": stiff_ref,
            "centrifugal_integral": cf_d,
            "int_tan2n_over_sin3": sp.tan(th / 2)**(2 * n) / sp.sin(th)**3,
            "int_sin3_tan2n": sp.sin(th)**3 * sp.tan(th / 2)**(2 * n),
            "int_sin3": sp.sin(th)**3,
        }
        for th0_deg in (0, 20):
            th0 = sp.pi * th0_deg / 180
            th0_mp = mp.pi * th0_deg / 180
            num = {}
            qerr = {}
            for key, f in named.items():
                num[key], qerr[key] = numeric_integral(f, th0_mp)
            # Lagrange coefficients integrated numerically
            def integ_coeff(c):
                c = sp.expand(c)
                # fix E = h = R = rho0 = 1, nu = 17/100 and integrate over theta
                params = {E: 1, h: 1, nu: sp.Rational(17, 100), R: 1, rho0: 1}
                val, _ = numeric_integral(c.subs(params), th0_mp)
                return val
            Im = num["I_m"]
            m_ = mp.pi * Im
            G_ = 2 * mp.pi * num["gyro_integral"]
            nK = -G_ / m_
            K = nK / n
            Lam = num["stiffness_integral"] / (12 * Im)
            c_cf = num["centrifugal_integral"] / Im
            c_split = num["J"] / (2 * Im)
            # check with Lagrange coefficients (E=h=R=rho0=1, nu=0.17)
            lag_m = integ_coeff(ep["p''"])
            lag = {
                "p''": lag_m,
                "Omega*q'": integ_coeff(ep.get("q'*Omega", 0)) if ep.get("q'*Omega", 0) != 0 else mp.mpf(0),
                "Omega'*q": integ_coeff(ep.get("Omega'*q", 0)) if ep.get("Omega'*q", 0) != 0 else mp.mpf(0),
                "Omega^2*p": integ_coeff(ep.get("p*Omega^2", 0)) if ep.get("p*Omega^2", 0) != 0 else mp.mpf(0),
                "p": integ_coeff(ep["p"]),
            }
            labels_p = sorted(ep.keys())
            labels_q = sorted(eq_q.keys())
            # per unit modal mass
            coef_Oq = lag["Omega*q'"] / lag_m          # = -2 n K
            coef_dOq = lag["Omega'*q"] / lag_m         # = -n K
            coef_O2p = lag["Omega^2*p"] / lag_m        # = -c
            nu_num = mp.mpf(17) / 100
            omega0_sq = lag["p"] / lag_m               # with E=h=R=rho=1
            Lam_lag = omega0_sq * (1 + nu_num)
            # q equation
            lag_mq = integ_coeff(eq_q["q''"])
            coef_q_Op = integ_coeff(eq_q["p'*Omega"]) / lag_mq
            # mass non-uniformity via discriminant at small eps
            m_pp1 = mp.pi * num["J"] / 2
            e_ = mp.mpf('1e-15')
            Mpp = m_ + e_ * m_pp1
            Mqq = m_ - e_ * m_pp1
            Mpq = mp.mpf(0)
            tr = Mpp + Mqq
            disc = mp.sqrt((Mpp - Mqq)**2 + 4 * Mpq**2)
            mu_hi, mu_lo = (tr + disc) / 2, (tr - disc) / 2
            # omega^2 = k / mu ; omega_high - omega_low, relative to omega0 = sqrt(k/m)
            split_disc = (mp.sqrt(m_ / mu_lo) - mp.sqrt(m_ / mu_hi)) / e_
            lower = "p" if m_pp1 > 0 else "q"

            case = {
                "n": n,
                "theta0_deg": th0_deg,
                "theta0_rad": nstr(th0_mp),
                "membrane_strains": membrane,
                "curvatures": curv,
                "structure_checks": struct,
                "I_m": nstr(Im),
                "J": nstr(num["J"]),
                "gyro_integral": nstr(num["gyro_integral"]),
                "stiffness_integral": nstr(num["stiffness_integral"]),
                "centrifugal_integral": nstr(num["centrifugal_integral"]),
                "int_tan2n_over_sin3": nstr(num["int_tan2n_over_sin3"]),
                "int_sin3_tan2n": nstr(num["int_sin3_tan2n"]),
                "modal_mass_over_rho_h_R2": nstr(m_),
                "G_over_rho_h_R2": nstr(G_),
                "k_over_D_1mnu_pi_over_R2": nstr(num["stiffness_integral"]),
                "centrifugal_a_over_rho_h_R2": nstr(mp.pi * num["centrifugal_integral"]),
                "centrifugal_a_pq": "0",
                "inertia_Iz_over_rho_h_R4": nstr(2 * mp.pi * num["int_sin3"]),
                "nK": nstr(nK),
                "K": nstr(K),
                "Lambda": nstr(Lam),
                "c_centrifugal": nstr(c_cf),
                "c_split": nstr(c_split),
                "c_split_discriminant_check": mp.nstr(split_disc, 12),
                "lower_frequency_coordinate": lower,
                "mass_matrix_over_rho0_h_R2": {
                    "m_pp": f"{nstr(m_)} + eps*{nstr(m_pp1)}",
                    "m_qq": f"{nstr(m_)} - eps*{nstr(m_pp1)}",
                    "m_pq": "0",
                },
                "lagrange_check_per_unit_modal_mass": {
                    "p_eq_Omega_qdot": nstr(coef_Oq),
                    "p_eq_Omegadot_q": nstr(coef_dOq),
                    "p_eq_Omega2_p": nstr(coef_O2p),
                    "q_eq_Omega_pdot": nstr(coef_q_Op),
                    "Lambda_from_lagrange_nu_0.17": nstr(Lam_lag),
                    "terms_in_p_equation": labels_p,
                    "terms_in_q_equation": labels_q,
                },
                "quad_error_estimates_max": mp.nstr(max(qerr.values()), 3),
            }
            # consistency of Lagrange-derived numbers with the named integrals
            assert abs(coef_Oq - (-2 * nK)) < mp.mpf('1e-30')
            assert abs(coef_dOq - (-nK)) < mp.mpf('1e-30')
            assert abs(coef_q_Op - (2 * nK)) < mp.mpf('1e-30')
            assert abs(coef_O2p + c_cf) < mp.mpf('1e-30')
            assert abs(Lam_lag - Lam) < mp.mpf('1e-30') * Lam
            assert abs(split_disc - c_split) < mp.mpf('1e-10')

            # exact forms
            x_up = sp.cos(th0)
            exact = {}
            exact_err = mp.mpf(0)
            try:
                ex = {k: exact_integral(f, x_up) for k, f in named.items()}
                exI = ex["I_m"]
                exact_q = {
                    "K": tidy(-2 * ex["gyro_integral"] / (n * exI)),
                    "Lambda": tidy(ex["stiffness_integral"] / (12 * exI)),
                    "c_centrifugal": tidy(ex["centrifugal_integral"] / exI),
                    "c_split": tidy(ex["J"] / (2 * exI)),
                }
                numref = dict(num)
                numref.update({"K": K, "Lambda": Lam, "c_centrifugal": c_cf, "c_split": c_split})
                for k, v in list(ex.items()) + list(exact_q.items()):
                    exact[k] = sp.sstr(v)
                    d = abs(mp.mpf(sp.N(v, 45)) - numref[k])
                    exact_err = max(exact_err, d / max(abs(numref[k]), 1))
            except Exception as exc:  # pragma: no cover
                exact = {"error": repr(exc)}
            case["exact"] = exact
            case["exact_vs_numeric_max_rel_diff"] = mp.nstr(exact_err, 3)
            assert exact_err < mp.mpf('1e-30'), exact_err
            if n == 2:
                case["int_tan4_over_sin3"] = case["int_tan2n_over_sin3"]
                case["int_sin3_tan4"] = case["int_sin3_tan2n"]
            if n == 2 and th0_deg == 0:
                vals = {"K_n2": K, "Lambda_n2": Lam, "c_split_n2": c_split, "I_m_n2": Im,
                        "int_tan4_over_sin3": num["int_tan2n_over_sin3"],
                        "int_sin3_tan4": num["int_sin3_tan2n"]}
                for k, a in anchors.items():
                    anchor_check[k] = {"anchor": sp.sstr(a), "anchor_value": nstr(sp.N(a, 45)),
                                       "derived": nstr(vals[k]),
                                       "agree": bool(abs(mp.mpf(sp.N(a, 45)) - vals[k]) < mp.mpf('1e-30'))}
            cases.append(case)

        # --- thin ring check (same kinetic machinery, theta = pi/2, U=0, V=1, W=-n)
        ringsub = {Us: 0, Vs: 1, Ws: -n, st: 1, ct: 0}
        mr = 2 * Tpoly.coeff_monomial(pd**2).subs(ringsub)
        Gr = Tpoly.coeff_monomial(Om * pd * q).subs(ringsub)
        cfr = 2 * Tpoly.coeff_monomial(Om**2 * p**2).subs(ringsub)
        Jr = 2 * Tpoly.coeff_monomial(pd**2 * eps).subs(ringsub)
        Kr = sp.simplify(-Gr / (n * mr))
        ring.append({"n": n, "K_ring": sp.sstr(Kr), "K_ring_value": nstr(sp.N(Kr, 40)),
                     "equals_2_over_n2p1": bool(sp.simplify(Kr - sp.Rational(2, n**2 + 1)) == 0),
                     "c_centrifugal_ring": sp.sstr(sp.simplify(cfr / mr)),
                     "c_split_ring": sp.sstr(sp.simplify(Jr / (2 * mr)))})
        print(f"  done n={n} at {time.time() - t_start:.1f}s", file=sys.stderr)

    out = {
        "generator": "tests/reference/derive_reference.py (sympy %s, mpmath %s)" % (
            sp.__version__, mp.__version__),
        "conventions": (
            "Sphere radius R, thickness h; theta = meridian angle from the pole in [theta0, pi/2], "
            "phi circumferential in [0, 2pi). Lame A=R, B=R sin(theta), R1=R2=R. u meridional "
            "(increasing theta), v circumferential (increasing phi), w outward normal. Mode n: "
            "u=U(p cos n phi + q sin n phi), v=V(p sin n phi - q cos n phi), w=W(p cos n phi + q sin n phi), "
            "U=V=sin(theta) tan^n(theta/2), W=-(n+cos theta) tan^n(theta/2). Love first approximation; "
            "bending density D/2[kap1^2+kap2^2+2nu kap1 kap2+2(1-nu)chi^2], chi=tau/2, "
            "D=E h^3/(12(1-nu^2)), dA=R^2 sin(theta) dtheta dphi. Case frame turns at Omega about z; "
            "z = symmetry axis from the centre toward the pole (theta=0); e1=(cos th cos ph, cos th sin ph, -sin th), "
            "e2=(-sin ph, cos ph, 0), m=(sin th cos ph, sin th sin ph, cos th), (e1,e2,m) right-handed. "
            "T=1/2 int rho h |ds/dt + Omega z x (R m + s)|^2 dA = 1/2 m(p'^2+q'^2) + G Omega (p'q - q'p) "
            "+ 1/2 Omega^2 a (p^2+q^2) + const; Pi = k/2 (p^2+q^2). m = rho h R^2 pi I_m, "
            "G = rho h R^2 2pi gyro_integral, a = rho h R^2 pi centrifugal_integral, "
            "k = D(1-nu) pi/R^2 stiffness_integral. Per unit modal mass: "
            "p'' - 2nK Omega q' - nK Omega' q + (omega0^2 - c Omega^2) p = 0, "
            "q'' + 2nK Omega p' + nK Omega' p + (omega0^2 - c Omega^2) q = 0, nK = -G/m, "
            "omega0^2 = k/m, Lambda = omega0^2 rho R^4 (1+nu)/(E h^2) = stiffness_integral/(12 I_m), "
            "c = centrifugal_integral/I_m. Density rho0(1+eps cos 2n phi): m_pp = m + eps rho0 h R^2 pi J/2, "
            "m_qq = m - eps rho0 h R^2 pi J/2, m_pq = 0; c_split = (omega_high-omega_low)/(omega0 eps) "
            "= J/(2 I_m) to first order. Integrals are over theta in [theta0, pi/2]. "
            "Numbers: mpmath quad at 40 digits, printed with 25 significant digits. Exact forms: sympy, "
            "via x = cos(theta)."),
        "integrand_definitions": {
            "I_m": "(U^2+V^2+W^2) sin(theta)",
            "J": "(U^2+W^2-V^2) sin(theta)",
            "gyro_integral": "V (U cos(theta) + W sin(theta)) sin(theta)",
            "stiffness_integral": "4 n^2 (n^2-1)^2 tan^(2n)(theta/2)/sin^3(theta)  "
                                  "(= R^4 (kap1_hat^2 + kap2_hat^2 ... ) reduced: kap1 = -kap2 = n(n^2-1) tan^n(theta/2)/(R^2 sin^2 theta) (p cos + q sin), "
                                  "chi = n(n^2-1) tan^n(theta/2)/(R^2 sin^2 theta) (q cos - p sin); k = D(1-nu) pi/R^2 * this integral)",
            "centrifugal_integral": "((U cos(theta) + W sin(theta))^2 + V^2) sin(theta)",
            "int_tan2n_over_sin3": "tan^(2n)(theta/2)/sin^3(theta)",
            "int_sin3_tan2n": "sin^3(theta) tan^(2n)(theta/2)",
            "inertia_Iz_over_rho_h_R4": "2 pi int sin^3(theta) (constant term: T0 = 1/2 Iz Omega^2)",
        },
        "anchors_n2_theta0_0": anchor_check,
        "cases": cases,
        "ring": ring,
    }
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "reference.json")
    with open(path, "w") as fh:
        json.dump(out, fh, indent=1)
        fh.write("\n")
    print(f"wrote {path} in {time.time() - t_start:.1f}s", file=sys.stderr)


if __name__ == "__main__":
    main()
