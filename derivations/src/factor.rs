//! Factoring for display: pulling the factors the physics predicts (`1 - ν`, `p² + q²`) out of
//! an expanded expression, with an exact check that the product gives the expression back.

use hrg_algebra::{Expr, Monomial, Symbol};

/// A factor to try.
#[derive(Clone, Debug)]
pub enum Factor {
    /// `1 - s` for a symbol `s` (e.g. `1 - ν`).
    OneMinus(Symbol),
    /// `a² + b²` for two symbols (e.g. `p² + q²`).
    SumOfSquares(Symbol, Symbol),
}

impl Factor {
    fn expr(&self) -> Expr {
        match self {
            Factor::OneMinus(s) => &Expr::int(1) - &Expr::sym(s.clone()),
            Factor::SumOfSquares(a, b) => {
                &Expr::monomial(Monomial::power(a.clone(), 2))
                    + &Expr::monomial(Monomial::power(b.clone(), 2))
            }
        }
    }

    /// `e / factor` when the factor divides `e` exactly.
    fn divide(&self, e: &Expr) -> Option<Expr> {
        let q = match self {
            Factor::OneMinus(s) => {
                // e = A + B s with B = -A  =>  e = A (1 - s)
                let by = e.collect(|x| x == s);
                let a = by.get(&Monomial::one()).cloned().unwrap_or_default();
                let b = by
                    .get(&Monomial::power(s.clone(), 1))
                    .cloned()
                    .unwrap_or_default();
                if by.len() > 2 || a.is_zero() || &a + &b != Expr::zero() {
                    return None;
                }
                a
            }
            Factor::SumOfSquares(x, y) => {
                let by = e.collect(|s| s == x || s == y);
                let cx = by
                    .get(&Monomial::power(x.clone(), 2))
                    .cloned()
                    .unwrap_or_default();
                let cy = by
                    .get(&Monomial::power(y.clone(), 2))
                    .cloned()
                    .unwrap_or_default();
                if by.len() != 2 || cx.is_zero() || cx != cy {
                    return None;
                }
                cx
            }
        };
        (&q * &self.expr() == *e).then_some(q)
    }
}

/// `e = c · f₁ · f₂ ...` with the candidate factors that divide `e` (in the order given), or
/// `None` when none does. The product is checked to be `e` exactly.
pub fn factorise(e: &Expr, candidates: &[Factor]) -> Option<Vec<Expr>> {
    let mut rest = e.clone();
    let mut found = Vec::new();
    for f in candidates {
        if let Some(q) = f.divide(&rest) {
            rest = q;
            found.push(f.expr());
        }
    }
    if found.is_empty() {
        return None;
    }
    let mut factors = vec![rest];
    factors.extend(found);
    let product = factors
        .iter()
        .skip(1)
        .fold(factors[0].clone(), |acc, f| &acc * f);
    (product == *e).then_some(factors)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_one_minus_nu_and_sum_of_squares() {
        let nu = Symbol::param("ν");
        let (p, q) = (Symbol::coord("p"), Symbol::coord("q"));
        let d = Expr::sym(Symbol::param("D"));
        let f = [
            Factor::OneMinus(nu.clone()),
            Factor::SumOfSquares(p.clone(), q.clone()),
        ];
        let e = &(&d * &f[0].expr()) * &f[1].expr();
        let got = factorise(&e, &f).unwrap();
        assert_eq!(got, vec![d.clone(), f[0].expr(), f[1].expr()]);
        // not divisible: D (1 + ν)
        let e2 = &d * &(&Expr::int(1) + &Expr::sym(nu));
        assert!(factorise(&e2, &f[..1]).is_none());
    }
}
