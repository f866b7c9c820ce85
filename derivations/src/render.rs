//! The one renderer of derivation steps: plain text (terminal and snapshots), Markdown with
//! GitHub math (docs) and LaTeX.
//!
//! Floats print with [`SIGNIFICANT`] significant digits (`-0` prints as `0`); exact quantities
//! print exactly. Long text equations wrap between top-level terms, so that a snapshot diff
//! shows which term of which equation changed.

use crate::step::{Derivation, Equation, Grouping, Rhs, Step};
use hrg_algebra::render::{self as arender, Options};
use hrg_algebra::{Expr, Style};

/// Significant digits of every printed float.
pub const SIGNIFICANT: usize = 10;

/// Width at which text equations wrap.
pub const WIDTH: usize = 100;

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Plain Unicode text.
    Text,
    /// Markdown with `$...$` / `$$...$$` math.
    Markdown,
    /// LaTeX.
    Latex,
}

/// `x` with `digits` significant digits, `-0` normalised, scientific outside `[1e-4, 1e9)`.
pub fn float(x: f64, digits: usize) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let mut e = x.abs().log10().floor() as i32;
    // Rounding may carry into a new leading digit (9.9999999999 -> 10.00000000).
    let rounded: f64 = format!("{:.*e}", digits - 1, x).parse().unwrap_or(x);
    if rounded.abs() >= 10f64.powi(e + 1) {
        e += 1;
    }
    if (-4..9).contains(&e) {
        let decimals = (digits as i32 - 1 - e).max(0) as usize;
        let s = format!("{x:.decimals$}");
        if s.starts_with("-") && s.trim_start_matches(['-', '0', '.']).is_empty() {
            return s[1..].to_string();
        }
        s
    } else {
        format!("{:.*e}", digits - 1, x)
    }
}

/// An input parameter echoed as given (shortest round-trip form; scientific when large or
/// small), e.g. `0.015`, `7.67e10`, `20`.
pub fn input(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if (1e-4..1e6).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A float with the project's fixed precision.
pub fn num(x: f64) -> String {
    float(x, SIGNIFICANT)
}

/// A step number with its own precision ([`crate::step::Number::digits`]) or the default.
pub fn number_value(n: &crate::step::Number) -> String {
    if n.digits == 0 {
        num(n.value)
    } else {
        float(n.value, n.digits)
    }
}

fn opts(integrated: bool) -> Options {
    if integrated {
        Options::integrated()
    } else {
        Options::default()
    }
}

fn expr_terms(
    e: &Expr,
    grouping: &Grouping,
    style: Style,
    integrated: bool,
) -> Vec<(bool, String)> {
    let o = opts(integrated);
    match grouping {
        Grouping::Plain => arender::terms_with(e, style, &o),
        Grouping::Factored(_) => vec![(false, factored(e, grouping, style, integrated))],
        g => {
            // One "term" per group, already signed inside.
            let s = arender::collected(e, |x| g.selects(x), style, &o);
            split_top_level(&s)
        }
    }
}

/// A factor common to every term of a sum: a positive rational, a monomial of constants and
/// parameters, and possibly `1 - ν`.
#[derive(Clone, Debug, PartialEq)]
pub struct CommonFactor {
    /// The rational content (positive).
    pub scale: hrg_algebra::Q,
    /// The constants and parameters (smallest positive powers).
    pub monomial: hrg_algebra::Monomial,
    /// `Some(ν)` when `1 - ν` divides the rest.
    pub one_minus: Option<hrg_algebra::Symbol>,
}

impl CommonFactor {
    /// The factor as an expression.
    pub fn expr(&self) -> Expr {
        let base = Expr::monomial(self.monomial.clone()).scale(&self.scale);
        match &self.one_minus {
            Some(s) => &base * &(&Expr::int(1) - &Expr::sym(s.clone())),
            None => base,
        }
    }

    /// `D/2`, `π R² h ρ₀`, `Ē (1 - ν)`, `1/4 C`.
    pub fn render(&self, style: Style) -> String {
        let m = arender::monomial(&self.monomial, style);
        let single = self.monomial.factors().count() == 1;
        let one = hrg_algebra::qi(1);
        let (num, den) = (self.scale.numer(), self.scale.denom());
        let mut out = if self.scale == one {
            m
        } else if num == one.numer() && single {
            match style {
                Style::Text => format!("{m}/{den}"),
                Style::Latex => format!("\\frac{{{m}}}{{{den}}}"),
            }
        } else {
            format!("{}{}{m}", style.rational(&self.scale), style.product_sep())
        };
        if let Some(s) = &self.one_minus {
            out.push_str(style.product_sep());
            out.push_str(&format!("(1 - {})", style.symbol(s)));
        }
        out
    }
}

/// `(c, e / c)` for the factor `c` common to every term of `e`: the monomial of constants and
/// parameters (their smallest positive powers), with the rational content of the coefficients
/// when they are rationals (no `ln 2`, `π` in the rest) and `1 - ν` when it divides the rest, when `e` has more than one
/// term and there is such a monomial. The product is checked to give `e` back exactly.
pub fn common_factor(e: &Expr) -> Option<(CommonFactor, Expr)> {
    use hrg_algebra::{Monomial, Q, Symbol};
    if e.len() < 2 {
        return None;
    }
    let mut common: Option<std::collections::BTreeMap<Symbol, i32>> = None;
    for (m, _, _) in e.terms() {
        let here: std::collections::BTreeMap<Symbol, i32> = m
            .factors()
            .filter(|(s, k)| *k > 0 && matches!(s, Symbol::Param(_) | Symbol::Const(_)))
            .map(|(s, k)| (s.clone(), k))
            .collect();
        common = Some(match common {
            None => here,
            Some(c) => c
                .into_iter()
                .filter_map(|(s, k)| here.get(&s).map(|h| (s, k.min(*h))))
                .collect(),
        });
    }
    let common = common?;
    // ln 2 and the θ₀ logarithms stay inside: they are numbers, not factors of the physics
    let common: Vec<(Symbol, i32)> = common
        .into_iter()
        .filter(|(s, _)| !matches!(s, Symbol::Const(n) if n.text.starts_with("ln")))
        .collect();
    if common.is_empty() {
        return None;
    }
    let m = Monomial::from_pairs(common.iter().cloned());
    let inv = Monomial::from_pairs(common.into_iter().map(|(s, k)| (s, -k)));
    let mut rest = e.times_monomial(&inv);
    // the rational content, when every coefficient is a constant and no term holds a number
    // such as ln 2 or π (M_pp = π R² h ρ₀ [(20 ln 2 - 37/3) ε₀ + ...] keeps I_m visible)
    let numbers = rest
        .terms()
        .any(|(m, _, _)| m.factors().any(|(s, _)| matches!(s, Symbol::Const(_))));
    let consts: Option<Vec<Q>> = if numbers {
        None
    } else {
        rest.terms().map(|(_, _, c)| c.as_constant()).collect()
    };
    let one = hrg_algebra::qi(1);
    let mut scale = one.clone();
    if let Some(cs) = consts {
        scale = hrg_algebra::fraction::rational_content(&cs);
        rest = rest.scale(&(&one / &scale));
    }
    let nu = Symbol::param("ν");
    let mut one_minus = None;
    if let Some(f) = crate::factor::factorise(&rest, &[crate::factor::Factor::OneMinus(nu.clone())])
        && f.len() == 2
        && !f[0].is_empty()
    {
        rest = f[0].clone();
        one_minus = Some(nu);
    }
    let c = CommonFactor {
        scale,
        monomial: m,
        one_minus,
    };
    (&c.expr() * &rest == *e).then_some((c, rest))
}

/// `c [rest]` with the rest collected on the grouping's symbols (one line).
fn factored(e: &Expr, grouping: &Grouping, style: Style, integrated: bool) -> String {
    let inner = match grouping {
        Grouping::Factored(v) => Grouping::Symbols(v.clone()),
        g => g.clone(),
    };
    let o = opts(integrated);
    let body = |x: &Expr| arender::collected(x, |s| inner.selects(s), style, &o);
    match common_factor(e) {
        Some((c, rest)) => {
            let c = c.render(style);
            match style {
                Style::Text => format!("{c} [{}]", body(&rest)),
                Style::Latex => format!("{c}\\left[{}\\right]", body(&rest)),
            }
        }
        None => body(e),
    }
}

/// Splits a rendered sum at its top-level ` + ` / ` - ` (outside parentheses and braces).
fn split_top_level(s: &str) -> Vec<(bool, String)> {
    let mut out = Vec::new();
    let mut depth = 0i32;
    let mut cur = String::new();
    let mut neg = false;
    let chars: Vec<char> = s.chars().collect();
    let mut i = 0;
    if chars.first() == Some(&'-') {
        neg = true;
        i = 1;
    }
    while i < chars.len() {
        let c = chars[i];
        match c {
            '(' | '{' | '[' => depth += 1,
            ')' | '}' | ']' => depth -= 1,
            _ => {}
        }
        if depth == 0
            && c == ' '
            && i + 2 < chars.len()
            && (chars[i + 1] == '+' || chars[i + 1] == '-')
            && chars[i + 2] == ' '
        {
            out.push((neg, std::mem::take(&mut cur)));
            neg = chars[i + 1] == '-';
            i += 3;
            continue;
        }
        cur.push(c);
        i += 1;
    }
    out.push((neg, cur));
    out
}

fn wrap(lead: &str, terms: &[(bool, String)]) -> String {
    let indent = " ".repeat(lead.chars().count());
    let mut lines: Vec<String> = Vec::new();
    let mut line = lead.to_string();
    let mut first = true;
    for (neg, body) in terms {
        let piece = match (first, neg) {
            (true, true) => format!("-{body}"),
            (true, false) => body.clone(),
            (false, true) => format!(" - {body}"),
            (false, false) => format!(" + {body}"),
        };
        if !first && line.chars().count() + piece.chars().count() > WIDTH {
            lines.push(line);
            line = format!("{indent}{}", piece.trim_start());
        } else {
            line.push_str(&piece);
        }
        first = false;
    }
    if terms.is_empty() {
        line.push('0');
    }
    lines.push(line);
    lines.join("\n")
}

fn rhs_text(rhs: &Rhs, lead: &str) -> String {
    match rhs {
        Rhs::Expr {
            expr,
            grouping: Grouping::Factored(inner),
            integrated,
        } => match common_factor(expr) {
            Some((common, rest)) => {
                let g = Grouping::Symbols(inner.clone());
                let c = common.render(Style::Text);
                let body = wrap(
                    &format!("{lead}{c} ["),
                    &expr_terms(&rest, &g, Style::Text, *integrated),
                );
                format!("{body}]")
            }
            None => wrap(
                lead,
                &expr_terms(
                    expr,
                    &Grouping::Symbols(inner.clone()),
                    Style::Text,
                    *integrated,
                ),
            ),
        },
        Rhs::Expr {
            expr,
            grouping,
            integrated,
        } => wrap(lead, &expr_terms(expr, grouping, Style::Text, *integrated)),
        Rhs::Fraction(f) => {
            let one = format!("{lead}{}", f.render(Style::Text, &Options::integrated()));
            if one.chars().count() <= WIDTH {
                return one;
            }
            // Too long for a line: the numerator, then "/ (denominator)", each wrapped.
            let o = Options::integrated();
            let num = wrap(
                &format!("{lead}("),
                &arender::terms_with(&f.num, Style::Text, &o),
            );
            let indent = " ".repeat(lead.chars().count());
            let den = wrap(
                &format!("{indent}/ ("),
                &arender::terms_with(&f.den, Style::Text, &o),
            );
            format!("{num})\n{den})")
        }
        Rhs::Vector { components, basis } => {
            wrap(lead, &vector_terms(components, basis, Style::Text))
        }
        Rhs::Product(fs) => format!("{lead}{}", product(fs, Style::Text)),
        Rhs::Matrix(m) => {
            let cells: Vec<Vec<String>> = m
                .iter()
                .map(|row| row.iter().map(|e| arender::expr(e, Style::Text)).collect())
                .collect();
            let cols = cells.first().map_or(0, |r| r.len());
            let widths: Vec<usize> = (0..cols)
                .map(|j| {
                    cells
                        .iter()
                        .map(|r| r[j].chars().count())
                        .max()
                        .unwrap_or(0)
                })
                .collect();
            let indent = " ".repeat(lead.chars().count());
            cells
                .iter()
                .enumerate()
                .map(|(i, r)| {
                    let row: Vec<String> = r
                        .iter()
                        .enumerate()
                        .map(|(j, c)| format!("{c:<w$}", w = widths[j]))
                        .collect();
                    let pre = if i == 0 { lead } else { &indent };
                    format!("{pre}[ {} ]", row.join("   "))
                        .trim_end()
                        .to_string()
                })
                .collect::<Vec<_>>()
                .join("\n")
        }
        Rhs::Text(l) => format!("{lead}{}", l.text),
        Rhs::Stated { text, source } => {
            let indent = " ".repeat(lead.chars().count());
            format!("{lead}{}\n{indent}[stated: {source}]", text.text)
        }
        Rhs::List {
            prefix,
            items,
            brackets,
        } => format!("{lead}{}", list(prefix, items, *brackets, Style::Text)),
    }
}

/// `prefix (a, b, c)`, or `none` for an empty list.
fn list(
    prefix: &crate::step::Label,
    items: &[Expr],
    brackets: (&str, &str),
    style: Style,
) -> String {
    let none = match style {
        Style::Text => "none",
        Style::Latex => "\\text{none}",
    };
    if items.is_empty() {
        return none.into();
    }
    let body = items
        .iter()
        .map(|e| arender::expr(e, style))
        .collect::<Vec<_>>()
        .join(", ");
    let (open, close) = match (style, brackets) {
        (Style::Latex, ("{", "}")) => ("\\{", "\\}"),
        (_, b) => b,
    };
    let pre = match style {
        Style::Text => &prefix.text,
        Style::Latex => &prefix.latex,
    };
    format!("{pre}{open}{body}{close}")
}

/// The signed terms `c₁ e₁ + c₂ e₂ + ...` of a vector on a basis (zero components dropped; a
/// component with several terms in parentheses).
fn vector_terms(
    components: &[Expr],
    basis: &[crate::step::Label],
    style: Style,
) -> Vec<(bool, String)> {
    let terms: Vec<(bool, String)> = components
        .iter()
        .zip(basis)
        .filter(|(c, _)| !c.is_zero())
        .map(|(c, b)| {
            let name = match style {
                Style::Text => &b.text,
                Style::Latex => &b.latex,
            };
            if c.len() > 1 {
                let s = arender::expr(c, style);
                match style {
                    Style::Text => (false, format!("({s}) {name}")),
                    Style::Latex => (false, format!("\\left({s}\\right) {name}")),
                }
            } else {
                let s = arender::expr(c, style);
                match s.strip_prefix('-') {
                    Some(rest) => (true, format!("{rest}{}{name}", style.product_sep())),
                    None => (false, format!("{s}{}{name}", style.product_sep())),
                }
            }
        })
        .collect();
    if terms.is_empty() {
        vec![(false, "0".into())]
    } else {
        terms
    }
}

/// A product of factors: each factor with more than one term in parentheses.
fn product(fs: &[Expr], style: Style) -> String {
    let parts: Vec<String> = fs
        .iter()
        .map(|f| {
            let mut terms = arender::terms_with(f, style, &Options::default());
            // a factor such as 1 + ν reads with its positive constant first (terms_with puts
            // the constant last unless it is the only positive term, which then leads: 1 - ν)
            let has_constant = f
                .terms()
                .any(|(m, h, c)| m.is_one() && h.is_one() && c.as_constant().is_some());
            if has_constant && terms.len() > 1 && terms.last().is_some_and(|(neg, _)| !neg) {
                terms.rotate_right(1);
            }
            let s = arender::join_terms(&terms);
            // a quotient is wrapped too, so that "a / b (1 - ν)" cannot be misread
            if f.len() > 1 || (style == Style::Text && s.contains(" / ") && fs.len() > 1) {
                match style {
                    Style::Text => format!("({s})"),
                    Style::Latex => format!("\\left({s}\\right)"),
                }
            } else {
                s
            }
        })
        .collect();
    parts.join(style.product_sep())
}

/// The LaTeX of a right-hand side.
pub fn rhs_latex(rhs: &Rhs) -> String {
    match rhs {
        Rhs::Expr {
            expr,
            grouping,
            integrated,
        } => {
            let o = opts(*integrated);
            match grouping {
                Grouping::Plain => arender::expr_with(expr, Style::Latex, &o),
                Grouping::Factored(_) => factored(expr, grouping, Style::Latex, *integrated),
                g => arender::collected(expr, |x| g.selects(x), Style::Latex, &o),
            }
        }
        Rhs::Fraction(f) => f.render(Style::Latex, &Options::integrated()),
        Rhs::Vector { components, basis } => {
            arender::join_terms(&vector_terms(components, basis, Style::Latex))
        }
        Rhs::Product(fs) => product(fs, Style::Latex),
        Rhs::Matrix(m) => {
            let rows: Vec<String> = m
                .iter()
                .map(|r| {
                    r.iter()
                        .map(|e| arender::expr(e, Style::Latex))
                        .collect::<Vec<_>>()
                        .join(" & ")
                })
                .collect();
            format!(
                "\\begin{{pmatrix}} {} \\end{{pmatrix}}",
                rows.join(" \\\\ ")
            )
        }
        Rhs::Text(l) => l.latex.clone(),
        Rhs::Stated { text, .. } => text.latex.clone(),
        Rhs::List {
            prefix,
            items,
            brackets,
        } => list(prefix, items, *brackets, Style::Latex),
    }
}

/// The note printed under an equation: `stated: source` for a stated relation.
pub fn equation_note(e: &Equation) -> Option<String> {
    match &e.rhs {
        Rhs::Stated { source, .. } => Some(format!("stated: {source}")),
        _ => None,
    }
}

/// The number `(S.k)` of equation `k` (from 1) of step `S`.
pub fn equation_number(step_index: usize, k: usize) -> String {
    format!("({step_index}.{k})")
}

fn equation_text(e: &Equation, number: &str) -> String {
    let lead = format!("  {number:<7} {} {} ", e.lhs.text, e.relation);
    rhs_text(&e.rhs, &lead)
}

/// Folds every line longer than [`WIDTH`] columns: at the last top-level ` + `, ` - `, `, `
/// or `; ` before the limit (else the last space), the continuation aligned four columns
/// right of the line's indentation. Applies to any step, so no terminal line exceeds
/// [`WIDTH`] columns.
pub fn fold(text: &str) -> String {
    let mut out = Vec::new();
    for line in text.split('\n') {
        let mut rest: String = line.to_string();
        let leading = line.chars().take_while(|c| *c == ' ').count();
        let indent = leading + 4;
        let pad = " ".repeat(indent);
        let mut first = true;
        loop {
            let chars: Vec<char> = rest.chars().collect();
            if chars.len() <= WIDTH {
                out.push(rest);
                break;
            }
            // never cut inside the leading indentation (that would leave an empty line)
            let start = if first { leading } else { indent };
            let mut depth = 0i32;
            // open parentheses, `true` for a function's argument (`ln(1 + cos θ₀)`)
            let mut args: Vec<bool> = Vec::new();
            let (mut best_op, mut best_div, mut best_space) = (None, None, None);
            for i in start..WIDTH.min(chars.len()) {
                match chars[i] {
                    '(' | '[' | '{' => {
                        depth += 1;
                        args.push(i > 0 && chars[i - 1].is_alphabetic());
                    }
                    ')' | ']' | '}' => {
                        depth -= 1;
                        args.pop();
                    }
                    ' ' if i > start + 8 => {
                        best_space = Some(i);
                        let next = chars.get(i + 1).copied();
                        let after = chars.get(i + 2).copied();
                        if depth == 0
                            && matches!(next, Some('+') | Some('-') | Some('='))
                            && after == Some(' ')
                        {
                            best_op = Some(i);
                        }
                        if depth == 0 && i > 0 && matches!(chars[i - 1], ',' | ';') {
                            best_op = Some(i);
                        }
                        // the outermost operator, never inside a function's argument
                        if !args.iter().any(|a| *a)
                            && matches!(next, Some('/') | Some('+') | Some('-'))
                            && after == Some(' ')
                            && best_div.is_none_or(|(d, _)| depth <= d)
                        {
                            best_div = Some((depth, i));
                        }
                    }
                    _ => {}
                }
            }
            let Some(cut) = best_op.or(best_div.map(|(_, i)| i)).or(best_space) else {
                out.push(rest);
                break;
            };
            let head: String = chars[..cut].iter().collect();
            let tail: String = chars[cut..].iter().collect();
            out.push(head.trim_end().to_string());
            rest = format!("{pad}{}", tail.trim_start());
            first = false;
        }
    }
    out.join("\n")
}

fn latex_relation(r: &str) -> &str {
    match r {
        "≈" => "\\approx",
        ":=" => ":=",
        "⇒" => "\\Rightarrow",
        other => other,
    }
}

/// The LaTeX of a whole equation `lhs rel rhs`.
pub fn equation_latex(e: &Equation) -> String {
    format!(
        "{} {} {}",
        e.lhs.latex,
        latex_relation(e.relation),
        rhs_latex(&e.rhs)
    )
}

fn paragraph(s: &str, indent: &str) -> String {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in s.split_whitespace() {
        if !line.is_empty()
            && line.chars().count() + 1 + word.chars().count() > WIDTH - indent.len()
        {
            lines.push(format!("{indent}{line}"));
            line.clear();
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(format!("{indent}{line}"));
    }
    lines.join("\n")
}

fn number_line(n: &crate::step::Number) -> String {
    let unit = if n.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", n.unit)
    };
    let note = if n.note.is_empty() {
        String::new()
    } else {
        format!("    ({})", n.note)
    };
    let line = format!("    {} = {}{unit}{note}", n.label.text, number_value(n));
    if line.chars().count() <= WIDTH || note.is_empty() {
        return line;
    }
    // a long note goes on its own line(s)
    format!(
        "    {} = {}{unit}\n{}",
        n.label.text,
        number_value(n),
        paragraph(&format!("({})", n.note), "        ")
    )
}

/// A table cell: input columns on the [`grid`] format, the others with fixed precision.
fn cell(t: &crate::step::Table, j: usize, x: f64) -> String {
    if j < t.input_columns { grid(x) } else { num(x) }
}

/// A grid value (a table's input column): 6 significant digits, trailing zeros dropped.
pub fn grid(x: f64) -> String {
    let s = float(x, 6);
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Escapes `|` for a Markdown table cell.
fn md_cell(s: &str) -> String {
    s.replace('|', "\\|")
}

fn table_text(t: &crate::step::Table) -> String {
    let cells: Vec<Vec<String>> = t
        .rows
        .iter()
        .map(|r| r.iter().enumerate().map(|(j, x)| cell(t, j, *x)).collect())
        .collect();
    let widths: Vec<usize> = (0..t.headers.len())
        .map(|j| {
            cells
                .iter()
                .map(|r| r.get(j).map_or(0, |c| c.chars().count()))
                .chain(std::iter::once(t.headers[j].chars().count()))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut out = format!("  {}:\n", t.title);
    let line = |v: &[String]| {
        let parts: Vec<String> = v
            .iter()
            .enumerate()
            .map(|(j, c)| format!("{c:>w$}", w = widths[j]))
            .collect();
        format!("    {}\n", parts.join("  "))
    };
    out.push_str(&line(&t.headers));
    for r in &cells {
        out.push_str(&line(r));
    }
    out
}

fn table_markdown(t: &crate::step::Table) -> String {
    let mut out = format!(
        "**{}**\n\n| {} |\n|{}\n",
        t.title,
        t.headers.join(" | "),
        "---|".repeat(t.headers.len())
    );
    for r in &t.rows {
        out.push_str(&format!(
            "| {} |\n",
            r.iter()
                .enumerate()
                .map(|(j, x)| cell(t, j, *x))
                .collect::<Vec<_>>()
                .join(" | ")
        ));
    }
    out.push('\n');
    out
}

/// One step as plain text.
pub fn step_text(s: &Step, index: usize) -> String {
    let mut out = String::new();
    out.push_str(&format!("Step {index}. {}  [{}]\n", s.title, s.id));
    out.push_str(&format!("  Source: {}\n", s.source));
    out.push_str(&paragraph(&s.explanation_numbered(index), "  "));
    out.push('\n');
    if !s.equations.is_empty() {
        out.push('\n');
        for (k, e) in s.equations.iter().enumerate() {
            out.push_str(&equation_text(e, &equation_number(index, k + 1)));
            out.push('\n');
        }
    }
    if !s.numbers.is_empty() {
        out.push_str("\n  Numbers:\n");
        for n in &s.numbers {
            out.push_str(&number_line(n));
            out.push('\n');
        }
    }
    for t in &s.tables {
        out.push('\n');
        out.push_str(&table_text(t));
    }
    if !s.checks.is_empty() {
        out.push_str("\n  Checks:\n");
        for c in &s.checks {
            let one = format!("    {} {}", check_mark(c), check_body(c));
            if one.chars().count() <= WIDTH {
                out.push_str(&one);
            } else {
                let body = paragraph(&check_body(c), "           ");
                out.push_str(&format!("    {} {}", check_mark(c), body.trim_start()));
            }
            out.push('\n');
        }
    }
    let mut folded = fold(&s.resolve(index, &out));
    folded.push('\n');
    folded
}

/// `[pass]` or `[FAIL]`.
pub fn check_mark(c: &crate::step::Check) -> &'static str {
    if c.passed { "[pass]" } else { "[FAIL]" }
}

/// `label (tolerance)`.
pub fn check_body(c: &crate::step::Check) -> String {
    if c.tolerance.is_empty() {
        c.label.clone()
    } else {
        format!("{} ({})", c.label, c.tolerance)
    }
}

/// One step as Markdown (GitHub math).
pub fn step_markdown(s: &Step, index: usize) -> String {
    let mut out = String::new();
    out.push_str(&format!("## Step {index}. {}\n\n", s.title));
    out.push_str(&format!(
        "<a id=\"{}\"></a>*Source: {}*\n\n",
        s.id, s.source
    ));
    out.push_str(&s.explanation_numbered(index));
    out.push_str("\n\n");
    for (k, e) in s.equations.iter().enumerate() {
        out.push_str(&format!(
            "$$\n{} \\qquad {}\n$$\n\n",
            equation_latex(e),
            equation_number(index, k + 1)
        ));
        if let Some(note) = equation_note(e) {
            out.push_str(&format!("*[{}]*\n\n", note));
        }
    }
    if !s.numbers.is_empty() {
        out.push_str("| quantity | value | unit | note |\n|---|---|---|---|\n");
        for n in &s.numbers {
            out.push_str(&format!(
                "| ${}$ | {} | {} | {} |\n",
                n.label.latex,
                number_value(n),
                md_cell(&n.unit),
                md_cell(&n.note)
            ));
        }
        out.push('\n');
    }
    for t in &s.tables {
        out.push_str(&table_markdown(t));
    }
    if !s.checks.is_empty() {
        out.push_str("Checks:\n\n");
        for c in &s.checks {
            out.push_str(&format!("- {} {}\n", check_mark(c), check_body(c)));
        }
        out.push('\n');
    }
    s.resolve(index, &out)
}

/// Escapes prose for LaTeX text mode (the Unicode letters stay; a Unicode engine sets them).
fn tex_text(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\textbackslash{}"),
            '_' | '&' | '%' | '$' | '#' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '^' => out.push_str("\\^{}"),
            '~' => out.push_str("\\~{}"),
            _ => out.push(c),
        }
    }
    out
}

/// One step as LaTeX.
pub fn step_latex(s: &Step, index: usize) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "\\subsection*{{Step {index}. {}}}\\label{{{}}}\n",
        tex_text(&s.title),
        s.id
    ));
    out.push_str(&format!(
        "\\emph{{Source: {}}}\n\n{}\n\n",
        tex_text(&s.source),
        tex_text(&s.explanation_numbered(index))
    ));
    for (k, e) in s.equations.iter().enumerate() {
        let note = equation_note(e)
            .map(|n| format!("\\quad\\text{{[{}]}}", tex_text(&n)))
            .unwrap_or_default();
        out.push_str(&format!(
            "\\begin{{equation*}}\n{}{note}\\tag{{{index}.{}}}\n\\end{{equation*}}\n",
            equation_latex(e),
            k + 1
        ));
    }
    if !s.numbers.is_empty() {
        out.push_str("\\begin{itemize}\n");
        for n in &s.numbers {
            let note = if n.note.is_empty() {
                String::new()
            } else {
                format!(" ({})", tex_text(&n.note))
            };
            out.push_str(&format!(
                "\\item ${}$ = {} {}{note}\n",
                n.label.latex,
                number_value(n),
                tex_text(&n.unit)
            ));
        }
        out.push_str("\\end{itemize}\n");
    }
    for t in &s.tables {
        out.push_str(&format!(
            "\\begin{{tabular}}{{{}}}\n\\multicolumn{{{}}}{{l}}{{{}}}\\\\\n{} \\\\\n",
            "r".repeat(t.headers.len()),
            t.headers.len(),
            tex_text(&t.title),
            t.headers
                .iter()
                .map(|h| tex_text(h))
                .collect::<Vec<_>>()
                .join(" & ")
        ));
        for r in &t.rows {
            let cells: Vec<String> = r.iter().enumerate().map(|(j, x)| cell(t, j, *x)).collect();
            out.push_str(&format!("{} \\\\\n", cells.join(" & ")));
        }
        out.push_str("\\end{tabular}\n");
    }
    if !s.checks.is_empty() {
        out.push_str("\\begin{itemize}\n");
        for c in &s.checks {
            out.push_str(&format!(
                "\\item {} {}\n",
                check_mark(c),
                tex_text(&check_body(c))
            ));
        }
        out.push_str("\\end{itemize}\n");
    }
    out
}

/// A whole derivation in the given format.
pub fn derivation(d: &Derivation, format: Format) -> String {
    let mut out = String::new();
    match format {
        Format::Text => {
            let bar = "=".repeat(WIDTH);
            let summary: Vec<String> = d
                .summary
                .lines()
                .map(|l| match l.strip_prefix("- ") {
                    Some(item) => format!("  - {}", paragraph(item, "    ").trim_start()),
                    None => paragraph(l, ""),
                })
                .collect();
            out.push_str(&format!(
                "{bar}\n{}\n{bar}\n{}\n\n",
                d.title,
                summary.join("\n")
            ));
            for (i, s) in d.steps.iter().enumerate() {
                out.push_str(&step_text(s, i + 1));
                out.push('\n');
            }
        }
        Format::Markdown => {
            out.push_str(&format!("# {}\n\n{}\n\n", d.title, d.summary));
            for (i, s) in d.steps.iter().enumerate() {
                out.push_str(&step_markdown(s, i + 1));
            }
        }
        Format::Latex => {
            out.push_str("% Compile with lualatex or xelatex (the prose is Unicode), e.g. inside\n% \\documentclass{article}\\usepackage{amsmath,fontspec}\\setmainfont{DejaVu Serif}\\begin{document} ... \\end{document}\n% (a main font with Greek, such as DejaVu Serif, is needed for the prose)\n");
            out.push_str(&format!(
                "\\section*{{{}}}\n{}\n\n",
                tex_text(&d.title),
                tex_text(&d.summary)
            ));
            for (i, s) in d.steps.iter().enumerate() {
                out.push_str(&step_latex(s, i + 1));
                out.push('\n');
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_have_fixed_significant_digits() {
        assert_eq!(float(5840.831126592777, 10), "5840.831127");
        assert_eq!(float(-0.0, 10), "0");
        assert_eq!(float(-1e-20, 3), "-1.00e-20");
        assert_eq!(float(0.2769909619616804, 10), "0.2769909620");
        assert_eq!(float(3203648.804771813, 10), "3203648.805");
        assert_eq!(float(7.67e10, 10), "7.670000000e10");
        assert_eq!(float(9.99999999999, 10), "10.00000000");
        assert_eq!(float(-9.99999999999, 10), "-10.00000000");
    }

    #[test]
    fn splits_top_level_sums_only() {
        let v = split_top_level("-a + (b - c) d - e");
        assert_eq!(
            v,
            vec![
                (true, "a".to_string()),
                (false, "(b - c) d".to_string()),
                (true, "e".to_string())
            ]
        );
    }
}
