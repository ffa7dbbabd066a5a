//! Check: validate the declarations and parse every expression against the declared names.
//! Every mistake becomes a `syn::Error` pointing at the offending token; independent mistakes
//! are collected in a [`Ctxt`] (as serde_derive does) and reported together. The checks that
//! need the derived equations (what the mass matrix and the residual depend on) are here too,
//! in [`derived_equations`], so that every user-facing rule lives in this one file.

use std::collections::BTreeMap;

use proc_macro2::{Span, TokenStream};
use syn::Ident;

use super::ast::{Bound, Decl, Expr, Item, LagrangianDef, Output};
use crate::eval::Env;
use crate::expr::{Id, Pool, SymbolId};
use crate::lagrange::{DeriveError, MechanicalSystem};
use crate::parse::{parse_tokens, Scope, Value, FUNCTIONS};
use crate::pipeline::Derived;
use crate::print::latex_symbol;
use crate::symbol::{Symbol, SymbolKind};

/// Collects errors so several independent ones are reported at once.
#[derive(Default)]
pub struct Ctxt(Option<syn::Error>);

impl Ctxt {
    /// Adds an error.
    pub fn push(&mut self, e: syn::Error) {
        match &mut self.0 {
            Some(all) => all.combine(e),
            None => self.0 = Some(e),
        }
    }

    /// Adds an error at `span`.
    pub fn error(&mut self, span: Span, message: impl std::fmt::Display) {
        self.push(syn::Error::new(span, message));
    }

    /// `Err` with all errors, if any.
    pub fn finish(self) -> Result<(), syn::Error> {
        match self.0 {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Whether any error was recorded.
    pub fn any(&self) -> bool {
        self.0.is_some()
    }
}

/// A named output as written: its scalar components (one, or `x`, `y`, `z` of a vector), each
/// a function of positions only. Its derivatives are taken by [`super::derive`].
#[derive(Debug, Clone)]
pub struct OutputExpr {
    /// The output's doc comment lines.
    pub docs: Vec<String>,
    /// The output's unit as written (`[m]`), shared by its components.
    pub unit: Option<String>,
    /// `(name, value)` per component: `head.x` style names, `name` alone for a scalar.
    pub components: Vec<(String, Id)>,
}

/// The token streams of the energies, so errors found only by the derivation point at the
/// energy they come from (the kinetic energy stands in for an absent one).
#[derive(Debug, Clone, Default)]
pub struct EnergyTokens {
    /// `kinetic = ...;`
    pub kinetic: TokenStream,
    /// `potential = ...;`
    pub potential: TokenStream,
    /// `dissipation = ...;`
    pub dissipation: TokenStream,
}

/// A model's declarations and their symbols: what checking settles once and every later stage
/// ([`super::derive`], [`super::emit`]) only reads, so [`Checked`] and
/// [`super::derive::Built`] hold it as one value instead of each repeating its fields.
#[derive(Debug, Clone)]
pub struct Declarations {
    /// The parsed definition.
    pub def: LagrangianDef,
    /// Declared coordinates.
    pub coordinates: Vec<Decl>,
    /// Declared parameters.
    pub parameters: Vec<Decl>,
    /// Declared excitation channels.
    pub excitation: Vec<Decl>,
    /// Coordinate symbols, in declaration order.
    pub coordinate_symbols: Vec<SymbolId>,
    /// Parameter symbols, in declaration order.
    pub parameter_symbols: Vec<SymbolId>,
    /// Channel symbols, in declaration order.
    pub channel_symbols: Vec<SymbolId>,
    /// The value of each parameter's default (`None`: the parameter is required), in
    /// declaration order; every value is finite and satisfies the parameter's bound.
    pub defaults: Vec<Option<f64>>,
    /// The declared default operating point `q0`, one finite value per coordinate in
    /// declaration order (0 where `operating_point { .. }` does not list the coordinate).
    pub operating_point: Vec<f64>,
    /// What the model declares, as plain data: the content of the generated
    /// `Model::DESCRIPTION`, also what a model loaded at run time describes itself by.
    pub description: Description,
}

/// One declared name as documentation: a coordinate, an excitation channel or a scalar output
/// channel (the plain-data twin of `model::Declared`).
#[derive(Debug, Clone, PartialEq)]
pub struct Declared {
    /// The name (`theta_n`; `head.x` for a component of a vector output).
    pub name: String,
    /// The unit as written between brackets (`N * m / rad`), `""` where none is declared.
    pub unit: String,
    /// The LaTeX the printed equations use for it (the declared `tex`, or the one derived from
    /// the name).
    pub tex: String,
    /// The first paragraph of its doc comment, on one line (`""` without one).
    pub doc: String,
}

/// A declared parameter as documentation, with its bound and default (the plain-data twin of
/// `model::DeclaredParameter`).
#[derive(Debug, Clone, PartialEq)]
pub struct DeclaredParameter {
    /// Name, unit, LaTeX and doc.
    pub declared: Declared,
    /// The declared sign constraint, if any.
    pub bound: Option<Bound>,
    /// The declared default's value, if any (finite, within the bound).
    pub default: Option<f64>,
}

/// Everything a model declares about itself, as plain data without tokens: names, units,
/// LaTeX, docs, bounds, defaults and the default operating point (the plain-data twin of
/// `model::Description`). The macro renders it as the constant `Model::DESCRIPTION`; a model
/// loaded at run time builds its description from the same value, so the two cannot differ.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Description {
    /// The model's name.
    pub name: String,
    /// The first paragraph of the model's doc comment, on one line.
    pub doc: String,
    /// The generalized coordinates, in equation order.
    pub coordinates: Vec<Declared>,
    /// The excitation channels, in declaration order.
    pub channels: Vec<Declared>,
    /// One entry per scalar output channel (`head.x`), with its output's unit and doc.
    pub outputs: Vec<Declared>,
    /// The parameters, in declaration order.
    pub parameters: Vec<DeclaredParameter>,
    /// The declared default operating point (0 where not declared), one per coordinate.
    pub operating_point: Vec<f64>,
    /// Whether the model declares a Rayleigh dissipation function.
    pub dissipation: bool,
    /// Whether `generate { sensitivities }` is declared.
    pub sensitivities: bool,
}

/// The first paragraph of doc comment lines (from the first non-empty line up to the next
/// empty one), joined on one line; a block comment's lines count as lines.
pub fn first_paragraph(lines: &[String]) -> String {
    lines
        .iter()
        // `split`, not `lines`: an empty doc line (`///`) is a paragraph break, one empty line.
        .flat_map(|l| l.split('\n'))
        .map(str::trim)
        .skip_while(|l| l.is_empty())
        .take_while(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// A declaration's name, unit, LaTeX (that of its symbol) and doc.
fn declared(pool: &Pool, d: &Decl, symbol: SymbolId) -> Declared {
    Declared {
        name: d.name.to_string(),
        unit: d.unit.clone().unwrap_or_default(),
        tex: latex_symbol(pool.symbol(symbol)),
        doc: first_paragraph(&doc_lines(&d.attrs)),
    }
}

/// The description of a checked model from its declarations, outputs and whether it has a
/// dissipation function: what `Model::DESCRIPTION` renders.
pub fn describe(
    pool: &Pool,
    declarations: &Declarations,
    outputs: &[OutputExpr],
    dissipation: bool,
) -> Description {
    let d = declarations;
    let list = |decls: &[Decl], symbols: &[SymbolId]| -> Vec<Declared> {
        decls
            .iter()
            .zip(symbols)
            .map(|(decl, &s)| declared(pool, decl, s))
            .collect()
    };
    let outputs = outputs
        .iter()
        .flat_map(|o| {
            let doc = first_paragraph(&o.docs);
            let unit = o.unit.clone().unwrap_or_default();
            o.components.iter().map(move |(name, _)| Declared {
                name: name.clone(),
                unit: unit.clone(),
                // `head.x` is written like a symbol `head_x`: `\mathrm{head}_{x}`.
                tex: latex_symbol(&Symbol::new(
                    &name.replace('.', "_"),
                    SymbolKind::Parameter,
                    0,
                    0,
                )),
                doc: doc.clone(),
            })
        })
        .collect();
    Description {
        name: d.def.name.to_string(),
        doc: first_paragraph(&doc_lines(&d.def.attrs)),
        coordinates: list(&d.coordinates, &d.coordinate_symbols),
        channels: list(&d.excitation, &d.channel_symbols),
        outputs,
        parameters: d
            .parameters
            .iter()
            .zip(&d.parameter_symbols)
            .zip(&d.defaults)
            .map(|((decl, &s), &default)| DeclaredParameter {
                declared: declared(pool, decl, s),
                bound: decl.bound,
                default,
            })
            .collect(),
        operating_point: d.operating_point.clone(),
        dissipation,
        sensitivities: generates(&d.def, "sensitivities"),
    }
}

/// A checked definition: declarations, their symbols, and every expression parsed.
#[derive(Debug, Clone)]
pub struct Checked {
    /// The pool holding every expression.
    pub pool: Pool,
    /// The declarations and their symbols.
    pub declarations: Declarations,
    /// The energies and generalized forces.
    pub system: MechanicalSystem,
    /// Named outputs, in declaration order.
    pub outputs: Vec<OutputExpr>,
    /// The energies' tokens, for errors found late.
    pub energy_tokens: EnergyTokens,
    /// Span of the kinetic energy (for errors found late).
    pub kinetic_span: Span,
}

/// Doc lines of attributes (`/// text` and `#[doc = "text"]`), trimmed.
pub fn doc_lines(attrs: &[syn::Attribute]) -> Vec<String> {
    attrs
        .iter()
        .filter(|a| a.path().is_ident("doc"))
        .filter_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) => match &nv.value {
                syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) => Some(s.value().trim().to_string()),
                _ => None,
            },
            _ => None,
        })
        .collect()
}

/// The body's items sorted by kind, each section at most once.
struct Sections<'a> {
    coordinates: Option<(Span, &'a Vec<Decl>)>,
    parameters: Option<(Span, &'a Vec<Decl>)>,
    excitation: Option<(Span, &'a Vec<Decl>)>,
    energies: BTreeMap<&'static str, (Span, &'a Expr)>,
    forces: Option<(Span, &'a Vec<(Ident, Expr)>)>,
    outputs: Option<(Span, &'a Vec<Output>)>,
    generate: Option<(Span, &'a Vec<Ident>)>,
    operating_point: Option<(Span, &'a Vec<(Ident, Expr)>)>,
    lets: Vec<(&'a Ident, &'a Expr)>,
}

impl<'a> Sections<'a> {
    fn decls(&self) -> [(&'static str, &'a [Decl]); 3] {
        fn of(s: Option<(Span, &Vec<Decl>)>) -> &[Decl] {
            s.map_or(&[][..], |(_, v)| v.as_slice())
        }
        [
            ("coordinate", of(self.coordinates)),
            ("parameter", of(self.parameters)),
            ("excitation channel", of(self.excitation)),
        ]
    }

    fn tokens_of(&self, key: &str) -> Option<TokenStream> {
        self.energies.get(key).map(|(_, e)| e.tokens.clone())
    }
}

fn sections<'a>(def: &'a LagrangianDef, cx: &mut Ctxt) -> Sections<'a> {
    let mut s = Sections {
        coordinates: None,
        parameters: None,
        excitation: None,
        energies: BTreeMap::new(),
        forces: None,
        outputs: None,
        generate: None,
        operating_point: None,
        lets: Vec::new(),
    };
    let once = |slot: &mut Option<(Span, &'a Vec<Decl>)>,
                span: Span,
                v: &'a Vec<Decl>,
                what: &str,
                cx: &mut Ctxt| {
        if slot.is_some() {
            cx.error(
                span,
                format!("`{what}` appears twice: declare all {what} in one block"),
            );
        } else {
            *slot = Some((span, v));
        }
    };
    for item in &def.items {
        match item {
            Item::Coordinates(sp, v) => once(&mut s.coordinates, *sp, v, "coordinates", cx),
            Item::Parameters(sp, v) => once(&mut s.parameters, *sp, v, "parameters", cx),
            Item::Excitation(sp, v) => once(&mut s.excitation, *sp, v, "excitation", cx),
            Item::Let(name, e) => s.lets.push((name, e)),
            Item::Energy(kind, sp, e) => {
                if s.energies.insert(kind.keyword(), (*sp, e)).is_some() {
                    cx.error(*sp, format!("`{}` is defined twice", kind.keyword()));
                }
            }
            Item::Forces(sp, v) => {
                if s.forces.replace((*sp, v)).is_some() {
                    cx.error(*sp, "`forces` appears twice");
                }
            }
            Item::Outputs(sp, v) => {
                if s.outputs.replace((*sp, v)).is_some() {
                    cx.error(*sp, "`outputs` appears twice");
                }
            }
            Item::OperatingPoint(sp, v) => {
                if s.operating_point.replace((*sp, v)).is_some() {
                    cx.error(*sp, "`operating_point` appears twice");
                }
            }
            Item::Generate(sp, v) => {
                if s.generate.replace((*sp, v)).is_some() {
                    cx.error(*sp, "`generate` appears twice");
                }
                for name in v {
                    if !OPTIONAL_ITEMS.contains(&name.to_string().as_str()) {
                        cx.error(
                            name.span(),
                            format!(
                                "unknown generated item `{name}`: `generate {{ ... }}` accepts {}",
                                OPTIONAL_ITEMS
                                    .iter()
                                    .map(|n| format!("`{n}`"))
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            ),
                        );
                    }
                }
            }
        }
    }
    s
}

/// A model needs at least one coordinate and a kinetic energy.
fn required_sections(def: &LagrangianDef, sec: &Sections, cx: &mut Ctxt) {
    match sec.coordinates {
        None => cx.error(
            def.name.span(),
            "missing `coordinates { ... }`: a model needs at least one generalized coordinate",
        ),
        Some((sp, v)) if v.is_empty() => cx.error(
            sp,
            "`coordinates` is empty: declare at least one generalized coordinate",
        ),
        _ => {}
    }
    if !sec.energies.contains_key("kinetic") {
        cx.error(
            def.name.span(),
            "missing `kinetic = ...;`: the kinetic energy is required",
        );
    }
}

const RESERVED: &[&str] = &["t"];

/// The optional generated items of `generate { ... }`: `sensitivities` emits
/// `linearize_with_sensitivities` and the `LinearSensitivity` implementation.
pub const OPTIONAL_ITEMS: &[&str] = &["sensitivities"];

/// Whether `generate { ... }` asks for `item` (a checked name of [`OPTIONAL_ITEMS`]).
pub fn generates(def: &LagrangianDef, item: &str) -> bool {
    def.items.iter().any(|i| match i {
        Item::Generate(_, v) => v.iter().any(|n| n == item),
        _ => false,
    })
}

/// Every declared name with what it is (`coordinate`, `parameter`, ...).
type Names = BTreeMap<String, (&'static str, Span)>;

/// Names are unique, not reserved, not built-in functions, and do not clash with the
/// operating-point names `q_0`; bounds and defaults are for parameters only.
fn declared_names(sec: &Sections, cx: &mut Ctxt) -> Names {
    let mut seen = Names::new();
    let mut declare = |name: &Ident, what: &'static str, cx: &mut Ctxt| {
        let text = name.to_string();
        if RESERVED.contains(&text.as_str()) {
            cx.error(name.span(), format!("`{text}` is reserved for time"));
        }
        if FUNCTIONS.iter().any(|(f, _)| *f == text) {
            cx.error(
                name.span(),
                format!("`{text}` is a built-in function and cannot be declared"),
            );
        }
        if let Some((prev, _)) = seen.get(&text) {
            cx.error(
                name.span(),
                format!("`{text}` is declared twice (already a {prev})"),
            );
        } else {
            seen.insert(text, (what, name.span()));
        }
    };
    for (what, decls) in sec.decls() {
        for d in decls {
            declare(&d.name, what, cx);
            if what == "parameter" {
                continue;
            }
            let plural = if what == "coordinate" {
                "coordinates"
            } else {
                "excitation channels"
            };
            if d.bound.is_some() {
                cx.error(
                    d.name.span(),
                    format!("bounds such as `> 0` apply to parameters, not {plural}"),
                );
            }
            if let Some(e) = &d.default {
                // A coordinate's "default" is its operating point, which has its own section.
                let hint = if what == "coordinate" {
                    format!(
                        ": a coordinate's default operating point goes in \
                         `operating_point {{ {} = {} }}`",
                        d.name, e.tokens
                    )
                } else {
                    String::new()
                };
                cx.push(syn::Error::new_spanned(
                    &e.tokens,
                    format!("default values apply to parameters, not {plural}{hint}"),
                ));
            }
        }
    }
    for (name, _) in &sec.lets {
        declare(name, "let binding", cx);
    }
    for d in sec.decls()[0].1 {
        let op = format!("{}_0", d.name);
        if let Some((what, sp)) = seen.get(&op) {
            cx.error(
                *sp,
                format!(
                    "`{op}` ({what}) clashes with the operating point of coordinate `{}`",
                    d.name
                ),
            );
        }
    }
    seen
}

/// Interns a symbol per declaration (rank = position) and declares it in `scope`.
fn declare_symbols(
    pool: &mut Pool,
    scope: &mut Scope,
    decls: &[Decl],
    make: fn(&str, u32) -> Symbol,
) -> Vec<SymbolId> {
    decls
        .iter()
        .enumerate()
        .map(|(i, d)| {
            let s = make(&d.name.to_string(), i as u32).with_latex(d.tex.clone());
            scope.declare(s.clone());
            pool.intern_symbol(s)
        })
        .collect()
}

/// Parses a scalar expression; a vector or matrix, or a parse error, is recorded.
fn scalar(pool: &mut Pool, scope: &Scope, e: &Expr, what: &str, cx: &mut Ctxt) -> Option<Id> {
    match parse_tokens(pool, scope, e.tokens.clone()) {
        Ok(Value::Scalar(id)) => Some(id),
        Ok(other) => {
            cx.push(syn::Error::new_spanned(
                &e.tokens,
                format!("{what} must be a scalar, found a {}", other.kind_name()),
            ));
            None
        }
        Err(err) => {
            cx.push(err);
            None
        }
    }
}

/// The value of a constant expression (numbers, `1 / 3`, functions of numbers), or `None` with
/// the mistake recorded: `what` (`the default of `k``) must be a scalar naming no symbol, whose
/// value is finite.
fn constant(pool: &mut Pool, scope: &Scope, e: &Expr, what: &str, cx: &mut Ctxt) -> Option<f64> {
    let id = scalar(pool, scope, e, what, cx)?;
    if let Some(&s) = pool.free_symbols(id).first() {
        cx.push(syn::Error::new_spanned(
            &e.tokens,
            format!(
                "{what} must be a constant, but it reads `{}`: write a number or an expression \
                 of numbers",
                pool.symbol(s).source()
            ),
        ));
        return None;
    }
    match pool.eval(id, &Env::new()) {
        Ok(v) if v.is_finite() => Some(v),
        _ => {
            cx.push(syn::Error::new_spanned(
                &e.tokens,
                format!("{what} is not a finite number"),
            ));
            None
        }
    }
}

/// Each default is a finite constant satisfying its parameter's bound.
fn defaults(
    pool: &mut Pool,
    scope: &Scope,
    parameters: &[Decl],
    cx: &mut Ctxt,
) -> Vec<Option<f64>> {
    parameters
        .iter()
        .map(|d| {
            let e = d.default.as_ref()?;
            let name = &d.name;
            let value = constant(pool, scope, e, &format!("the default of `{name}`"), cx)?;
            let violated = match d.bound {
                Some(Bound::Positive) if value <= 0.0 => Some("> 0"),
                Some(Bound::NonNegative) if value < 0.0 => Some(">= 0"),
                _ => None,
            };
            if let Some(bound) = violated {
                cx.push(syn::Error::new_spanned(
                    &e.tokens,
                    format!("the default {value} of `{name}` violates its bound `{bound}`"),
                ));
                return None;
            }
            Some(value)
        })
        .collect()
}

/// `a parameter`, `an excitation channel`: what a declared name is, with its article.
fn with_article(what: &str) -> String {
    let article = if what.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    };
    format!("{article} {what}")
}

/// The default operating point: a finite constant per listed coordinate, each at most once, 0
/// for the coordinates not listed.
fn operating_point(
    pool: &mut Pool,
    scope: &Scope,
    sec: &Sections,
    names: &Names,
    cx: &mut Ctxt,
) -> Vec<f64> {
    let coordinates = sec.decls()[0].1;
    let mut values = vec![0.0; coordinates.len()];
    let Some((_, list)) = sec.operating_point else {
        return values;
    };
    let mut given: BTreeMap<String, Span> = BTreeMap::new();
    for (q, e) in list {
        let name = q.to_string();
        let index = coordinates.iter().position(|d| d.name == name);
        if index.is_none() {
            match names.get(&name) {
                Some((what, _)) => cx.error(
                    q.span(),
                    format!(
                        "`{name}` is {}, not a coordinate: the operating point gives \
                         values of coordinates",
                        with_article(what)
                    ),
                ),
                None => cx.error(
                    q.span(),
                    format!(
                        "unknown coordinate `{name}`: the operating point gives values of \
                         declared coordinates"
                    ),
                ),
            }
        }
        if given.insert(name.clone(), q.span()).is_some() {
            cx.error(
                q.span(),
                format!("the operating point of `{name}` is given twice"),
            );
        }
        let value = constant(
            pool,
            scope,
            e,
            &format!("the operating point of `{name}`"),
            cx,
        );
        if let (Some(i), Some(v)) = (index, value) {
            values[i] = v;
        }
    }
    values
}

/// Generalized forces per coordinate (zero where none is given), or none at all.
fn forces(pool: &mut Pool, scope: &Scope, sec: &Sections, names: &Names, cx: &mut Ctxt) -> Vec<Id> {
    let Some((_, list)) = sec.forces else {
        return Vec::new();
    };
    let mut by_coord: BTreeMap<String, Id> = BTreeMap::new();
    for (q, e) in list {
        let name = q.to_string();
        match names.get(&name) {
            Some(("coordinate", _)) => {}
            Some((what, _)) => cx.error(
                q.span(),
                format!(
                    "`{name}` is {}, not a coordinate: generalized forces are given per \
                     coordinate",
                    with_article(what)
                ),
            ),
            None => cx.error(q.span(), format!("unknown coordinate `{name}`")),
        }
        if let Some(id) = scalar(pool, scope, e, "a generalized force", cx) {
            if by_coord.insert(name.clone(), id).is_some() {
                cx.error(q.span(), format!("force on `{name}` given twice"));
            }
        }
    }
    sec.decls()[0]
        .1
        .iter()
        .map(|d| {
            by_coord
                .get(&d.name.to_string())
                .copied()
                .unwrap_or(pool.zero())
        })
        .collect()
}

/// Outputs: unique names, scalars or vectors, functions of positions only.
fn outputs(pool: &mut Pool, scope: &Scope, sec: &Sections, cx: &mut Ctxt) -> Vec<OutputExpr> {
    let Some((_, list)) = sec.outputs else {
        return Vec::new();
    };
    let mut names: BTreeMap<String, Span> = BTreeMap::new();
    let mut outputs = Vec::new();
    for o in list {
        let name = o.name.to_string();
        if names.insert(name.clone(), o.name.span()).is_some() {
            cx.error(o.name.span(), format!("output `{name}` is defined twice"));
        }
        let components: Vec<(String, Id)> = match parse_tokens(pool, scope, o.value.tokens.clone())
        {
            Ok(Value::Scalar(id)) => vec![(name.clone(), id)],
            Ok(Value::Vector(v)) => ["x", "y", "z"]
                .iter()
                .zip(v)
                .map(|(c, id)| (format!("{name}.{c}"), id))
                .collect(),
            Ok(Value::Matrix(_)) => {
                cx.push(syn::Error::new_spanned(
                    &o.value.tokens,
                    "an output must be a scalar or a vector, found a matrix",
                ));
                continue;
            }
            Err(e) => {
                cx.push(e);
                continue;
            }
        };
        let moving = components.iter().any(|&(_, id)| {
            pool.any_symbol(id, &mut |s| {
                let sym = pool.symbol(s);
                sym.kind == SymbolKind::Coordinate && sym.order > 0
            })
        });
        if moving {
            cx.push(syn::Error::new_spanned(
                &o.value.tokens,
                "an output is a function of positions (coordinates, excitation, parameters); \
                 its velocity and acceleration are derived from it",
            ));
            continue;
        }
        outputs.push(OutputExpr {
            docs: doc_lines(&o.attrs),
            unit: o.unit.clone(),
            components,
        });
    }
    outputs
}

/// Checks a definition: declarations, names, and every expression parsed against them.
pub fn check(def: LagrangianDef) -> Result<Checked, syn::Error> {
    let mut cx = Ctxt::default();
    let sec = sections(&def, &mut cx);
    required_sections(&def, &sec, &mut cx);
    let names = declared_names(&sec, &mut cx);
    let [(_, coordinates), (_, parameters), (_, excitation)] = sec.decls();

    let mut pool = Pool::new();
    let mut scope = Scope::new();
    let coordinate_symbols =
        declare_symbols(&mut pool, &mut scope, coordinates, Symbol::coordinate);
    let parameter_symbols = declare_symbols(&mut pool, &mut scope, parameters, Symbol::parameter);
    let channel_symbols = declare_symbols(&mut pool, &mut scope, excitation, Symbol::excitation);
    scope.declare(Symbol::time("t"));

    let defaults = defaults(&mut pool, &scope, parameters, &mut cx);
    let operating_point = operating_point(&mut pool, &scope, &sec, &names, &mut cx);
    for (name, e) in &sec.lets {
        match parse_tokens(&mut pool, &scope, e.tokens.clone()) {
            Ok(v) => scope.bind(&name.to_string(), v),
            Err(err) => cx.push(err),
        }
    }
    let energy = |key: &str, pool: &mut Pool, cx: &mut Ctxt| {
        let (_, e) = sec.energies.get(key)?;
        scalar(pool, &scope, e, &format!("the `{key}` energy"), cx)
    };
    let kinetic = energy("kinetic", &mut pool, &mut cx);
    let potential = energy("potential", &mut pool, &mut cx);
    let dissipation = energy("dissipation", &mut pool, &mut cx);
    let forces = forces(&mut pool, &scope, &sec, &names, &mut cx);
    let outputs = outputs(&mut pool, &scope, &sec, &mut cx);

    let (Some(kinetic), false) = (kinetic, cx.any()) else {
        cx.finish()?;
        // Unreachable: without errors the kinetic energy was parsed.
        return Err(syn::Error::new(def.name.span(), "missing kinetic energy"));
    };
    let kinetic_tokens = sec.tokens_of("kinetic").unwrap_or_default();
    let energy_tokens = EnergyTokens {
        potential: sec
            .tokens_of("potential")
            .unwrap_or_else(|| kinetic_tokens.clone()),
        dissipation: sec
            .tokens_of("dissipation")
            .unwrap_or_else(|| kinetic_tokens.clone()),
        kinetic: kinetic_tokens,
    };
    let kinetic_span = sec
        .energies
        .get("kinetic")
        .map_or(def.name.span(), |k| k.1.span);
    let system = MechanicalSystem {
        coordinates: coordinate_symbols.clone(),
        kinetic,
        potential: potential.unwrap_or(pool.zero()),
        dissipation,
        forces,
    };
    // Copied out before `def` moves: the sections borrow from it.
    let (coordinates, parameters, excitation) = (
        coordinates.to_vec(),
        parameters.to_vec(),
        excitation.to_vec(),
    );
    let mut declarations = Declarations {
        def,
        coordinates,
        parameters,
        excitation,
        coordinate_symbols,
        parameter_symbols,
        channel_symbols,
        defaults,
        operating_point,
        description: Description::default(),
    };
    declarations.description = describe(&pool, &declarations, &outputs, dissipation.is_some());
    Ok(Checked {
        pool,
        declarations,
        system,
        outputs,
        energy_tokens,
        kinetic_span,
    })
}

/// A derivation error, pointed at the energy it comes from.
pub fn derivation_error(tokens: &EnergyTokens, e: &DeriveError) -> syn::Error {
    let at = match e {
        DeriveError::Forbidden { energy, .. } => match *energy {
            "potential energy" => &tokens.potential,
            "dissipation function" => &tokens.dissipation,
            _ => &tokens.kinetic,
        },
        _ => &tokens.kinetic,
    };
    syn::Error::new_spanned(at, e.to_string())
}

/// A symbol of `id` that `bad` selects, by its source name.
fn first_symbol(pool: &Pool, id: Id, bad: impl Fn(&Symbol) -> bool) -> Option<String> {
    let mut found = None;
    pool.any_symbol(id, &mut |s| {
        let sym = pool.symbol(s);
        // The last one visited, as the messages have always named.
        if bad(sym) {
            found = Some(sym.source());
        }
        false
    });
    found
}

/// Rules on the derived equations, which the generated functions' signatures rely on: the
/// generated `mass_matrix(p, q)` has no base-motion input, so a mass matrix that depends on the
/// excitation or on time is reported rather than emitted as code that cannot compile; and only
/// the position, velocity and acceleration of an excitation channel are inputs.
pub fn derived_equations(
    pool: &Pool,
    tokens: &EnergyTokens,
    derived: &Derived,
) -> Result<(), syn::Error> {
    let eq = &derived.equations;
    for &m in eq.mass.iter().flatten() {
        let time_or_base = |s: &Symbol| matches!(s.kind, SymbolKind::Excitation | SymbolKind::Time);
        if let Some(b) = first_symbol(pool, m, time_or_base) {
            return Err(syn::Error::new_spanned(
                &tokens.kinetic,
                format!(
                    "the mass matrix depends on `{b}`: the kinetic energy's quadratic part in \
                     the velocities must not depend on the excitation or on time"
                ),
            ));
        }
    }
    for &r in &eq.residual {
        let jerk = |s: &Symbol| s.kind == SymbolKind::Excitation && s.order > 2;
        if let Some(b) = first_symbol(pool, r, jerk) {
            return Err(syn::Error::new_spanned(
                &tokens.kinetic,
                format!(
                    "the equations contain `{b}`: only the position, velocity and acceleration \
                     of an excitation channel are inputs"
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::first_paragraph;

    #[test]
    fn the_first_paragraph_is_joined_on_one_line() {
        let lines = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let doc = lines(&["", "A first", "paragraph.", "", "A second."]);
        assert_eq!(first_paragraph(&doc), "A first paragraph.");
        // A block comment is one attribute of several lines.
        let block = lines(&["Block\n   comment.\n\n The rest."]);
        assert_eq!(first_paragraph(&block), "Block comment.");
        assert_eq!(first_paragraph(&[]), "");
    }
}
