//! The thesis's printed Tables 2, 3 and 4, transcribed into the expression language
//! (`tests/thesis/table*.txt`), and their term-by-term comparison with the derivation.
//!
//! File format: `#` comment lines (the header lists every OCR repair), blocks started by
//! `energy <name>` (Table 2) or `equation <coordinate>` (Tables 3, 4), one printed term per
//! line, and a closing `end` or `= 0`.
//!
//! Comparison: printed and derived expressions are simplified by the same core and split by
//! the same classifier ([`derivation::lagrange::split_terms`]), so each group (the coefficient
//! of an acceleration, of a velocity product, of a spring constant, of g, of an excitation
//! acceleration...) is compared on its own: symbolically (identical canonical form) and
//! numerically (seeded random evaluation, [`derivation::equality::equal`]).

use std::collections::BTreeMap;

use derivation::lagrange::split_terms;
use derivation::parse::{parse_scalar, Scope};
use derivation::{equality, Id, Node, Pool, SymbolId, SymbolKind};

/// One block of a transcribed table.
#[derive(Debug, Clone)]
pub struct Block {
    /// `kinetic`, `potential`, or a coordinate name.
    pub name: String,
    /// Printed terms: (line number, text).
    pub lines: Vec<(usize, String)>,
}

/// A parsed table file.
#[derive(Debug, Clone)]
pub struct TableFile {
    /// Header comment lines (without `#`).
    pub header: Vec<String>,
    /// Blocks in order.
    pub blocks: Vec<Block>,
}

/// Parses the line format.
pub fn parse_table_file(text: &str) -> Result<TableFile, String> {
    let mut header = Vec::new();
    let mut blocks: Vec<Block> = Vec::new();
    let mut open = false;
    for (i, raw) in text.lines().enumerate() {
        let n = i + 1;
        let line = raw.trim();
        if line.is_empty() {
            continue;
        }
        if let Some(c) = line.strip_prefix('#') {
            if blocks.is_empty() {
                header.push(c.strip_prefix(' ').unwrap_or(c).to_string());
            }
            continue;
        }
        if let Some(name) = line
            .strip_prefix("equation ")
            .or_else(|| line.strip_prefix("energy "))
        {
            if open {
                return Err(format!(
                    "line {n}: block opened before the previous one closed"
                ));
            }
            blocks.push(Block {
                name: name.trim().to_string(),
                lines: Vec::new(),
            });
            open = true;
            continue;
        }
        if line == "= 0" || line == "end" {
            if !open {
                return Err(format!("line {n}: `{line}` outside a block"));
            }
            open = false;
            continue;
        }
        match blocks.last_mut() {
            Some(b) if open => b.lines.push((n, line.to_string())),
            _ => return Err(format!("line {n}: term outside a block")),
        }
    }
    if open {
        return Err("the last block is not closed".into());
    }
    Ok(TableFile { header, blocks })
}

/// A parsed block: each printed term as an expression, and their sum.
#[derive(Debug, Clone)]
pub struct ParsedBlock {
    /// Block name.
    pub name: String,
    /// Printed terms.
    pub terms: Vec<(usize, String, Id)>,
    /// Their sum.
    pub total: Id,
}

/// Parses every term of a block.
pub fn parse_block(pool: &mut Pool, scope: &Scope, b: &Block) -> Result<ParsedBlock, String> {
    let mut terms = Vec::new();
    for (n, text) in &b.lines {
        let id = parse_scalar(pool, scope, text).map_err(|e| format!("line {n}: {e}"))?;
        terms.push((*n, text.clone(), id));
    }
    let total = pool.sum(terms.iter().map(|t| t.2).collect::<Vec<_>>());
    Ok(ParsedBlock {
        name: b.name.clone(),
        terms,
        total,
    })
}

/// The names HeadNeck4 declares, in declaration order, read from its definition in
/// `model/src/models/head_neck4.rs` (so the tables are parsed against the model itself).
pub struct ThesisNames {
    /// Coordinates.
    pub coordinates: Vec<String>,
    /// Parameters.
    pub parameters: Vec<String>,
    /// Excitation channels.
    pub excitation: Vec<String>,
}

/// The names of HeadNeck4 (parsed once).
pub fn thesis_names() -> &'static ThesisNames {
    static NAMES: std::sync::OnceLock<ThesisNames> = std::sync::OnceLock::new();
    NAMES.get_or_init(|| {
        use derivation::lagrangian::ast::Item;
        let def = derivation::lagrangian::source::definition(crate::HEAD_NECK4_SOURCE, "HeadNeck4")
            .unwrap_or_else(|e| panic!("HeadNeck4: {e}"));
        let mut names = ThesisNames {
            coordinates: Vec::new(),
            parameters: Vec::new(),
            excitation: Vec::new(),
        };
        for item in &def.items {
            let (list, decls) = match item {
                Item::Coordinates(_, d) => (&mut names.coordinates, d),
                Item::Parameters(_, d) => (&mut names.parameters, d),
                Item::Excitation(_, d) => (&mut names.excitation, d),
                _ => continue,
            };
            list.extend(decls.iter().map(|d| d.name.to_string()));
        }
        names
    })
}

/// A scope with the thesis model's names (the HeadNeck4 declaration order).
pub fn thesis_scope() -> Scope {
    let names = thesis_names();
    let refs =
        |v: &'static [String]| -> Vec<&'static str> { v.iter().map(String::as_str).collect() };
    Scope::mechanics(
        &refs(&names.parameters),
        &refs(&names.coordinates),
        &refs(&names.excitation),
    )
}

/// Result of comparing one group of terms.
#[derive(Debug, Clone)]
pub struct GroupComparison {
    /// Which group (`coefficient of dt(dt(theta_h))`, ...).
    pub group: String,
    /// Printed form (plain text, factored), or `0` when absent.
    pub printed: String,
    /// Derived form.
    pub derived: String,
    /// Whether they are equal.
    pub equal: bool,
}

/// Comparison of one block.
#[derive(Debug, Clone)]
pub struct BlockComparison {
    /// Block name.
    pub name: String,
    /// Groups in canonical order.
    pub groups: Vec<GroupComparison>,
}

fn factored(pool: &mut Pool, e: Id) -> String {
    let f = pool.factor_common(e);
    if f.rest == pool.one() || pool.terms(f.rest).len() < 2 {
        return pool.to_plain(e);
    }
    let rest = pool.to_plain(f.rest);
    if f.common == pool.one() {
        format!("({rest})")
    } else if f.common == pool.int(-1) {
        format!("-({rest})")
    } else {
        format!("{} * ({rest})", pool.to_plain(f.common))
    }
}

fn compare_maps(
    pool: &mut Pool,
    printed: BTreeMap<String, Id>,
    derived: BTreeMap<String, Id>,
) -> Vec<GroupComparison> {
    let mut keys: Vec<String> = printed.keys().chain(derived.keys()).cloned().collect();
    keys.sort();
    keys.dedup();
    let zero = pool.zero();
    keys.into_iter()
        .map(|k| {
            let p = *printed.get(&k).unwrap_or(&zero);
            let d = *derived.get(&k).unwrap_or(&zero);
            let p = pool.simplify(p);
            let d = pool.simplify(d);
            let equal = equality::equal(pool, p, d);
            GroupComparison {
                printed: factored(pool, p),
                derived: factored(pool, d),
                group: k,
                equal,
            }
        })
        .filter(|g| !(g.printed == "0" && g.derived == "0"))
        .collect()
}

fn sym_name(pool: &Pool, s: SymbolId) -> String {
    pool.symbol(s).source()
}

/// Coefficients of the monomials in `vars` (keys are the monomials printed), with the
/// remainder under `rest_key`.
fn coefficients(pool: &mut Pool, e: Id, vars: &[SymbolId], rest_key: &str) -> BTreeMap<String, Id> {
    let e = pool.simplify(e);
    let mut groups: BTreeMap<String, Vec<Id>> = BTreeMap::new();
    for t in pool.terms(e) {
        let (_, mono) = pool.split_coeff(t);
        let mut key_factors = Vec::new();
        for f in pool.factors(mono) {
            let (b, _) = pool.base_exp(f);
            if let Node::Symbol(s) = pool.node(b) {
                if vars.contains(s) {
                    key_factors.push(f);
                }
            }
        }
        let key_expr = pool.product(key_factors.clone());
        let key = if key_factors.is_empty() {
            rest_key.to_string()
        } else {
            format!("coefficient of {}", pool.to_plain(key_expr))
        };
        let inv = pool.powi(key_expr, -1);
        let c = pool.mul(t, inv);
        groups.entry(key).or_default().push(c);
    }
    groups.into_iter().map(|(k, v)| (k, pool.sum(v))).collect()
}

/// Symbols of a kind, by name, from the pool (declared by the scope when parsed).
fn find(pool: &Pool, name: &str, kind: SymbolKind, order: u8) -> Option<SymbolId> {
    pool.find_symbol(name, kind, order)
}

/// The groups of one equation of motion: accelerations, velocity products, springs (by
/// spring constant), gravity, excitation accelerations, other.
pub fn equation_groups(pool: &mut Pool, e: Id) -> BTreeMap<String, Id> {
    let coords: Vec<SymbolId> = thesis_names()
        .coordinates
        .iter()
        .filter_map(|c| find(pool, c, SymbolKind::Coordinate, 0))
        .collect();
    let vel: Vec<SymbolId> = coords
        .iter()
        .map(|&q| pool.differentiated_symbol(q, 1))
        .collect();
    let acc: Vec<SymbolId> = coords
        .iter()
        .map(|&q| pool.differentiated_symbol(q, 2))
        .collect();
    let e = pool.simplify(e);
    let parts = split_terms(pool, e, &vel, &acc);
    let mut out = BTreeMap::new();
    for (j, &m) in parts.mass_row.iter().enumerate() {
        out.insert(
            format!("1.{j} coefficient of {}", sym_name(pool, acc[j])),
            m,
        );
    }
    for (&(j, k), &c) in &parts.velocity_products {
        let key = if j == k {
            format!("2. coefficient of {}^2", sym_name(pool, vel[j]))
        } else {
            format!(
                "2. coefficient of {} * {}",
                sym_name(pool, vel[j]),
                sym_name(pool, vel[k])
            )
        };
        out.insert(key, c);
    }
    for (&j, &c) in &parts.gyroscopic {
        out.insert(
            format!("2.{j} coefficient of {}", sym_name(pool, vel[j])),
            c,
        );
    }
    let springs: Vec<SymbolId> = ["beta_theta_n", "beta_theta_h", "beta_phi_n", "beta_phi_h"]
        .iter()
        .filter_map(|b| find(pool, b, SymbolKind::Parameter, 0))
        .collect();
    let g: Vec<SymbolId> = find(pool, "g", SymbolKind::Parameter, 0)
        .into_iter()
        .collect();
    let mut spring_and_gravity = springs.clone();
    spring_and_gravity.extend(&g);
    for (k, v) in coefficients(
        pool,
        parts.statics,
        &spring_and_gravity,
        "static terms without springs or gravity",
    ) {
        let k = k.replace("coefficient of ", "3. coefficient of ");
        out.insert(k, v);
    }
    for (&s, &c) in &parts.excitation {
        out.insert(format!("4. coefficient of {}", sym_name(pool, s)), c);
    }
    if parts.other != pool.zero() {
        out.insert("5. other terms".to_string(), parts.other);
    }
    out
}

/// Compares a printed equation with a derived one, group by group.
pub fn compare_equation(pool: &mut Pool, name: &str, printed: Id, derived: Id) -> BlockComparison {
    let p = equation_groups(pool, printed);
    let d = equation_groups(pool, derived);
    BlockComparison {
        name: name.to_string(),
        groups: compare_maps(pool, p, d),
    }
}

/// The groups of an energy: kinetic by velocity monomials, potential by spring constants and g.
pub fn energy_groups(pool: &mut Pool, name: &str, e: Id) -> BTreeMap<String, Id> {
    let vars: Vec<SymbolId> = if name == "kinetic" {
        let mut v: Vec<SymbolId> = thesis_names()
            .coordinates
            .iter()
            .filter_map(|c| find(pool, c, SymbolKind::Coordinate, 1))
            .collect();
        v.extend(
            ["x", "y", "z"]
                .iter()
                .filter_map(|c| find(pool, c, SymbolKind::Excitation, 1)),
        );
        v
    } else {
        [
            "beta_theta_n",
            "beta_theta_h",
            "beta_phi_n",
            "beta_phi_h",
            "g",
        ]
        .iter()
        .filter_map(|b| find(pool, b, SymbolKind::Parameter, 0))
        .collect()
    };
    coefficients(pool, e, &vars, "remaining terms")
}

/// Compares a printed energy with a derived one.
pub fn compare_energy(pool: &mut Pool, name: &str, printed: Id, derived: Id) -> BlockComparison {
    let p = energy_groups(pool, name, printed);
    let d = energy_groups(pool, name, derived);
    BlockComparison {
        name: name.to_string(),
        groups: compare_maps(pool, p, d),
    }
}

/// The groups of a linearized equation: coefficients of the deviation accelerations
/// (M0 row), velocities (C0), displacements (K0), base accelerations (B0), the constant
/// (r0), and terms of second order in the deviations (dropped by a Jacobian linearization).
pub fn linear_groups(pool: &mut Pool, e: Id) -> BTreeMap<String, Id> {
    let e = pool.simplify(e);
    let coords: Vec<SymbolId> = thesis_names()
        .coordinates
        .iter()
        .filter_map(|c| find(pool, c, SymbolKind::Coordinate, 0))
        .collect();
    let mut vars: Vec<(SymbolId, String)> = Vec::new();
    for (j, &q) in coords.iter().enumerate() {
        vars.push((pool.differentiated_symbol(q, 2), format!("1.{j} M0")));
        vars.push((pool.differentiated_symbol(q, 1), format!("2.{j} C0")));
        vars.push((q, format!("3.{j} K0")));
    }
    for (j, c) in ["x", "y", "z"].iter().enumerate() {
        if let Some(s) = find(pool, c, SymbolKind::Excitation, 0) {
            vars.push((pool.differentiated_symbol(s, 2), format!("4.{j} B0")));
        }
    }
    let mut out: BTreeMap<String, Vec<Id>> = BTreeMap::new();
    for t in pool.terms(e) {
        let (_, mono) = pool.split_coeff(t);
        let mut hits = Vec::new();
        let mut degree = 0i64;
        for f in pool.factors(mono) {
            let (b, ex) = pool.base_exp(f);
            if let Some(s) = pool.as_symbol(b) {
                if let Some((_, group)) = vars.iter().find(|(v, _)| *v == s) {
                    hits.push((s, group.clone(), f));
                    degree += ex.numer();
                }
            }
        }
        match (degree, hits.as_slice()) {
            (0, _) => out.entry("5. r0 (constant)".into()).or_default().push(t),
            (1, [(s, group, f)]) => {
                let inv = pool.powi(*f, -1);
                let c = pool.mul(t, inv);
                out.entry(format!("{group}: coefficient of {}", sym_name(pool, *s)))
                    .or_default()
                    .push(c);
            }
            _ => {
                let key_factors: Vec<Id> = hits.iter().map(|h| h.2).collect();
                let key_expr = pool.product(key_factors);
                let inv = pool.powi(key_expr, -1);
                let c = pool.mul(t, inv);
                out.entry(format!(
                    "6. second order: coefficient of {}",
                    pool.to_plain(key_expr)
                ))
                .or_default()
                .push(c);
            }
        }
    }
    out.into_iter().map(|(k, v)| (k, pool.sum(v))).collect()
}

/// Compares a printed linearized equation with the Jacobian linearization.
pub fn compare_linear(pool: &mut Pool, name: &str, printed: Id, derived: Id) -> BlockComparison {
    let p = linear_groups(pool, printed);
    let d = linear_groups(pool, derived);
    BlockComparison {
        name: name.to_string(),
        groups: compare_maps(pool, p, d),
    }
}

/// The Jacobian linearization of a residual expression about the operating point `q_0` with
/// the base at rest, written in the deviations (the coordinate symbols themselves stand for
/// the deviations, as in the thesis's Table 4):
/// `r|0 + sum dr/dq''|0 q'' + dr/dq'|0 q' + dr/dq|0 q + dr/da|0 a`.
pub fn jacobian_linear(pool: &mut Pool, r: Id) -> Id {
    let coords: Vec<SymbolId> = thesis_names()
        .coordinates
        .iter()
        .filter_map(|c| find(pool, c, SymbolKind::Coordinate, 0))
        .collect();
    let zero = pool.zero();
    let mut op = std::collections::HashMap::new();
    let mut vars = Vec::new();
    for &q in &coords {
        let q0 = pool.symbol(q).operating_point();
        let q0 = pool.symbol_expr(q0);
        op.insert(q, q0);
        let v = pool.differentiated_symbol(q, 1);
        let a = pool.differentiated_symbol(q, 2);
        op.insert(v, zero);
        op.insert(a, zero);
        vars.extend([q, v, a]);
    }
    for c in ["x", "y", "z"] {
        if let Some(s) = find(pool, c, SymbolKind::Excitation, 0) {
            for k in 0..=2 {
                let d = pool.differentiated_symbol(s, k);
                op.insert(d, zero);
            }
            vars.push(pool.differentiated_symbol(s, 2));
        }
    }
    let mut terms = vec![pool.substitute(r, &op)];
    for v in vars {
        let d = pool.diff(r, v);
        let d = pool.substitute(d, &op);
        let x = pool.sym(v);
        terms.push(pool.mul(d, x));
    }
    let s = pool.sum(terms);
    pool.simplify(s)
}

/// A group key without its ordering prefix (`1.2 coefficient of ...` -> `coefficient of ...`).
pub fn label(key: &str) -> &str {
    key.trim_start_matches(|c: char| c.is_ascii_digit() || c == '.' || c == ' ')
}

/// Renders comparisons as a markdown section; returns the text and (equal, total) counts.
pub fn render_comparisons(title: &str, blocks: &[BlockComparison]) -> (String, usize, usize) {
    let mut s = format!("### {title}\n\n");
    let (mut equal, mut total) = (0, 0);
    for b in blocks {
        let e = b.groups.iter().filter(|g| g.equal).count();
        equal += e;
        total += b.groups.len();
        s.push_str(&format!(
            "**{}**: {e} of {} groups equal\n\n| group | printed | derived | |\n|---|---|---|---|\n",
            b.name,
            b.groups.len()
        ));
        for g in &b.groups {
            let mark = if g.equal { "equal" } else { "**differs**" };
            let group = label(&g.group);
            s.push_str(&format!(
                "| {group} | `{}` | `{}` | {mark} |\n",
                g.printed, g.derived
            ));
        }
        s.push('\n');
    }
    (s, equal, total)
}

/// Every group that differs, as `(table, block, group, printed, derived)`.
pub fn differences<'a>(
    table: &'a str,
    blocks: &'a [BlockComparison],
) -> impl Iterator<Item = (String, &'a GroupComparison)> + 'a {
    blocks.iter().flat_map(move |b| {
        b.groups
            .iter()
            .filter(|g| !g.equal)
            .map(move |g| (format!("{table} | {} | {}", b.name, label(&g.group)), g))
    })
}

/// One classified finding of `tests/thesis/findings.txt`.
#[derive(Debug, Clone)]
pub struct Finding {
    /// Identifier (`T3-2`).
    pub id: String,
    /// `misprint`, `substantive`, `ocr-ambiguous` or `method`.
    pub class: String,
    /// The root cause (`RC1`, an id of `tests/thesis/root_causes.txt`) of a misprint or a
    /// substantive finding; several findings may share one.
    pub root_cause: Option<String>,
    /// One-line title.
    pub title: String,
    /// Difference keys (`table3 | theta_n | coefficient of ...`) this finding explains.
    pub covers: Vec<String>,
    /// Other comparison in which every covered group must be equal (machine-checked evidence).
    pub equal_in: Option<String>,
    /// Covered groups (`<block> | <group>`) that are zero on both sides of the `equal_in`
    /// comparison (so it has no such group): claimed explicitly, never assumed from absence.
    pub zero_in_both: Vec<String>,
    /// Evidence text.
    pub evidence: String,
}

/// The keys of a finding's lines; any other `word:` at the start of a line is an error, so a
/// misspelled key cannot turn into evidence text.
pub const FINDING_KEYS: [&str; 5] = ["title", "covers", "equal-in", "zero-in-both", "root-cause"];

/// `Some(word)` when the line starts with `word:` (letters, digits, `-`, `_`) that is not one
/// of [`FINDING_KEYS`] followed by a space or the end of the line.
fn unknown_key(line: &str) -> Option<&str> {
    let (word, rest) = line.split_once(':')?;
    let looks_like_key = !word.is_empty()
        && word
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
    let known = FINDING_KEYS.contains(&word) && rest.starts_with(' ');
    (looks_like_key && !known).then_some(word)
}

/// Parses the findings file.
pub fn parse_findings(text: &str) -> Result<Vec<Finding>, String> {
    let mut out: Vec<Finding> = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.starts_with('#') && !line.starts_with("## ") {
            continue;
        }
        if let Some(head) = line.strip_prefix("## ") {
            let mut parts = head.split_whitespace();
            let id = parts
                .next()
                .ok_or(format!("line {}: no id", i + 1))?
                .to_string();
            let class = parts
                .next()
                .ok_or(format!("line {}: no class", i + 1))?
                .to_string();
            if !["misprint", "substantive", "ocr-ambiguous", "method"].contains(&class.as_str()) {
                return Err(format!("line {}: unknown class `{class}`", i + 1));
            }
            out.push(Finding {
                id,
                class,
                root_cause: None,
                title: String::new(),
                covers: Vec::new(),
                equal_in: None,
                zero_in_both: Vec::new(),
                evidence: String::new(),
            });
            continue;
        }
        let Some(f) = out.last_mut() else {
            if line.trim().is_empty() {
                continue;
            }
            return Err(format!("line {}: text before the first finding", i + 1));
        };
        if let Some(t) = line.strip_prefix("title: ") {
            f.title = t.trim().to_string();
        } else if let Some(c) = line.strip_prefix("covers: ") {
            f.covers.push(c.trim().to_string());
        } else if let Some(c) = line.strip_prefix("equal-in: ") {
            if f.equal_in.is_some() {
                return Err(format!("line {}: a second `equal-in`", i + 1));
            }
            f.equal_in = Some(c.trim().to_string());
        } else if let Some(c) = line.strip_prefix("zero-in-both: ") {
            f.zero_in_both.push(c.trim().to_string());
        } else if let Some(c) = line.strip_prefix("root-cause: ") {
            if f.root_cause.is_some() {
                return Err(format!("line {}: a second `root-cause`", i + 1));
            }
            f.root_cause = Some(c.trim().to_string());
        } else if let Some(key) = unknown_key(line) {
            return Err(format!(
                "line {}: unknown key `{key}:` (keys: {})",
                i + 1,
                FINDING_KEYS.join(", ")
            ));
        } else if !line.trim().is_empty() {
            if !f.evidence.is_empty() {
                f.evidence.push(' ');
            }
            f.evidence.push_str(line.trim());
        }
    }
    Ok(out)
}
