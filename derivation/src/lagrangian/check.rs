//! Check and derive: validate the declarations, parse every expression against the declared
//! names, and run the derivation pipeline. Every mistake becomes a `syn::Error` pointing at
//! the offending token; independent mistakes are collected and reported together.

use std::collections::HashMap;

use proc_macro2::Span;
use syn::Ident;

use super::ast::{Decl, Expr, Item, LagrangianDef, Output};
use crate::expr::{Id, Pool, SymbolId};
use crate::lagrange::{DeriveError, MechanicalSystem};
use crate::parse::{parse_tokens, Scope, Value, FUNCTIONS};
use crate::pipeline::{self, Derived};
use crate::symbol::{Symbol, SymbolKind};

/// A scalar output channel: one component of a named output.
#[derive(Debug, Clone)]
pub struct OutputChannel {
    /// `head_position.x` style name (`name` alone for a scalar output).
    pub name: String,
    /// The output's doc comment lines.
    pub docs: Vec<String>,
    /// Value, first and second time derivative.
    pub value: [Id; 3],
}

/// Everything the emitter needs.
#[derive(Debug, Clone)]
pub struct Built {
    /// The pool holding every expression.
    pub pool: Pool,
    /// The parsed definition.
    pub def: LagrangianDef,
    /// Declared coordinates, parameters, excitation channels.
    pub coordinates: Vec<Decl>,
    /// Parameters.
    pub parameters: Vec<Decl>,
    /// Excitation channels.
    pub excitation: Vec<Decl>,
    /// Their symbols, in the same order.
    pub coordinate_symbols: Vec<SymbolId>,
    /// Parameter symbols.
    pub parameter_symbols: Vec<SymbolId>,
    /// Channel symbols.
    pub channel_symbols: Vec<SymbolId>,
    /// The energies.
    pub system: MechanicalSystem,
    /// Equations, linearization and the mass/forcing program.
    pub derived: Derived,
    /// Scalar output channels.
    pub outputs: Vec<OutputChannel>,
    /// Span of the kinetic energy (for errors found late).
    pub kinetic_span: Span,
}

/// Collects errors so several independent ones are reported at once.
#[derive(Default)]
pub struct Errors(Option<syn::Error>);

impl Errors {
    /// Adds an error.
    pub fn push(&mut self, e: syn::Error) {
        match &mut self.0 {
            Some(all) => all.combine(e),
            None => self.0 = Some(e),
        }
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

fn docs_of(attrs: &[syn::Attribute]) -> Vec<String> {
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

/// Doc lines of attributes (for the emitter).
pub fn doc_lines(attrs: &[syn::Attribute]) -> Vec<String> {
    docs_of(attrs)
}

struct Sections<'a> {
    coordinates: Option<(Span, &'a Vec<Decl>)>,
    parameters: Option<(Span, &'a Vec<Decl>)>,
    excitation: Option<(Span, &'a Vec<Decl>)>,
    energies: HashMap<&'static str, (Span, &'a Expr)>,
    forces: Option<(Span, &'a Vec<(Ident, Expr)>)>,
    outputs: Option<(Span, &'a Vec<Output>)>,
    lets: Vec<(&'a Ident, &'a Expr)>,
}

fn sections<'a>(def: &'a LagrangianDef, errors: &mut Errors) -> Sections<'a> {
    let mut s = Sections {
        coordinates: None,
        parameters: None,
        excitation: None,
        energies: HashMap::new(),
        forces: None,
        outputs: None,
        lets: Vec::new(),
    };
    let once = |slot: &mut Option<(Span, &'a Vec<Decl>)>,
                span: Span,
                v: &'a Vec<Decl>,
                what: &str,
                errors: &mut Errors| {
        if slot.is_some() {
            errors.push(syn::Error::new(
                span,
                format!("`{what}` appears twice: declare all {what} in one block"),
            ));
        } else {
            *slot = Some((span, v));
        }
    };
    for item in &def.items {
        match item {
            Item::Coordinates(sp, v) => once(&mut s.coordinates, *sp, v, "coordinates", errors),
            Item::Parameters(sp, v) => once(&mut s.parameters, *sp, v, "parameters", errors),
            Item::Excitation(sp, v) => once(&mut s.excitation, *sp, v, "excitation", errors),
            Item::Let(name, e) => s.lets.push((name, e)),
            Item::Energy(kind, sp, e) => {
                if s.energies.insert(kind.keyword(), (*sp, e)).is_some() {
                    errors.push(syn::Error::new(
                        *sp,
                        format!("`{}` is defined twice", kind.keyword()),
                    ));
                }
            }
            Item::Forces(sp, v) => {
                if s.forces.replace((*sp, v)).is_some() {
                    errors.push(syn::Error::new(*sp, "`forces` appears twice"));
                }
            }
            Item::Outputs(sp, v) => {
                if s.outputs.replace((*sp, v)).is_some() {
                    errors.push(syn::Error::new(*sp, "`outputs` appears twice"));
                }
            }
        }
    }
    s
}

const RESERVED: &[&str] = &["t"];

/// Checks declarations and derives the model.
pub fn build(def: LagrangianDef) -> Result<Built, syn::Error> {
    let mut errors = Errors::default();
    let sec = sections(&def, &mut errors);
    let empty: Vec<Decl> = Vec::new();
    let coordinates = sec.coordinates.map_or(&empty, |c| c.1).clone();
    let parameters = sec.parameters.map_or(&empty, |c| c.1).clone();
    let excitation = sec.excitation.map_or(&empty, |c| c.1).clone();
    match sec.coordinates {
        None => errors.push(syn::Error::new(
            def.name.span(),
            "missing `coordinates { ... }`: a model needs at least one generalized coordinate",
        )),
        Some((sp, v)) if v.is_empty() => errors.push(syn::Error::new(
            sp,
            "`coordinates` is empty: declare at least one generalized coordinate",
        )),
        _ => {}
    }
    let kinetic = sec.energies.get("kinetic").copied();
    if kinetic.is_none() {
        errors.push(syn::Error::new(
            def.name.span(),
            "missing `kinetic = ...;`: the kinetic energy is required",
        ));
    }

    // Names: unique, not reserved, no clash with operating-point names.
    let mut seen: HashMap<String, (&'static str, Span)> = HashMap::new();
    let mut declare = |name: &Ident, what: &'static str, errors: &mut Errors| {
        let text = name.to_string();
        if RESERVED.contains(&text.as_str()) {
            errors.push(syn::Error::new(
                name.span(),
                format!("`{text}` is reserved for time"),
            ));
        }
        if FUNCTIONS.iter().any(|(f, _)| *f == text) {
            errors.push(syn::Error::new(
                name.span(),
                format!("`{text}` is a built-in function and cannot be declared"),
            ));
        }
        if let Some((prev, _)) = seen.get(&text) {
            errors.push(syn::Error::new(
                name.span(),
                format!("`{text}` is declared twice (already a {prev})"),
            ));
        } else {
            seen.insert(text, (what, name.span()));
        }
    };
    for d in &coordinates {
        declare(&d.name, "coordinate", &mut errors);
        if d.bound.is_some() {
            errors.push(syn::Error::new(
                d.name.span(),
                "bounds such as `> 0` apply to parameters, not coordinates",
            ));
        }
    }
    for d in &parameters {
        declare(&d.name, "parameter", &mut errors);
    }
    for d in &excitation {
        declare(&d.name, "excitation channel", &mut errors);
        if d.bound.is_some() {
            errors.push(syn::Error::new(
                d.name.span(),
                "bounds such as `> 0` apply to parameters, not excitation channels",
            ));
        }
    }
    for (name, _) in &sec.lets {
        declare(name, "let binding", &mut errors);
    }
    for d in coordinates.iter() {
        let op = format!("{}_0", d.name);
        if let Some((what, sp)) = seen.get(&op) {
            errors.push(syn::Error::new(
                *sp,
                format!(
                    "`{op}` ({what}) clashes with the operating point of coordinate `{}`",
                    d.name
                ),
            ));
        }
    }

    // Symbols and scope.
    let mut pool = Pool::new();
    let mut scope = Scope::new();
    let mut symbols = |decls: &[Decl], make: fn(&str, u32) -> Symbol, pool: &mut Pool| {
        decls
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let s = make(&d.name.to_string(), i as u32).with_latex(d.tex.clone());
                scope.declare(s.clone());
                pool.intern_symbol(s)
            })
            .collect::<Vec<_>>()
    };
    let coordinate_symbols = symbols(&coordinates, Symbol::coordinate, &mut pool);
    let parameter_symbols = symbols(&parameters, Symbol::parameter, &mut pool);
    let channel_symbols = symbols(&excitation, Symbol::excitation, &mut pool);
    scope.declare(Symbol::time("t"));

    for (name, e) in &sec.lets {
        match parse_tokens(&mut pool, &scope, e.tokens.clone()) {
            Ok(v) => scope.bind(&name.to_string(), v),
            Err(err) => errors.push(err),
        }
    }
    let scalar_expr = |e: &Expr, what: &str, pool: &mut Pool, errors: &mut Errors| -> Option<Id> {
        match parse_tokens(pool, &scope, e.tokens.clone()) {
            Ok(Value::Scalar(id)) => Some(id),
            Ok(other) => {
                errors.push(syn::Error::new_spanned(
                    &e.tokens,
                    format!("{what} must be a scalar, found a {}", other.kind_name()),
                ));
                None
            }
            Err(err) => {
                errors.push(err);
                None
            }
        }
    };
    let energy = |key: &str, pool: &mut Pool, errors: &mut Errors| {
        sec.energies
            .get(key)
            .and_then(|(_, e)| scalar_expr(e, &format!("the `{key}` energy"), pool, errors))
    };
    let kinetic_id = energy("kinetic", &mut pool, &mut errors);
    let potential_id = energy("potential", &mut pool, &mut errors);
    let dissipation_id = energy("dissipation", &mut pool, &mut errors);

    let mut forces = Vec::new();
    if let Some((_, list)) = sec.forces {
        let mut by_coord: HashMap<String, Id> = HashMap::new();
        for (q, e) in list {
            let name = q.to_string();
            match seen.get(&name) {
                Some(("coordinate", _)) => {}
                Some((what, _)) => errors.push(syn::Error::new(
                    q.span(),
                    format!("`{name}` is a {what}, not a coordinate: generalized forces are given per coordinate"),
                )),
                None => errors.push(syn::Error::new(
                    q.span(),
                    format!("unknown coordinate `{name}`"),
                )),
            }
            if let Some(id) = scalar_expr(e, "a generalized force", &mut pool, &mut errors) {
                if by_coord.insert(name.clone(), id).is_some() {
                    errors.push(syn::Error::new(
                        q.span(),
                        format!("force on `{name}` given twice"),
                    ));
                }
            }
        }
        for d in &coordinates {
            let f = by_coord
                .get(&d.name.to_string())
                .copied()
                .unwrap_or(pool.zero());
            forces.push(f);
        }
    }

    // Outputs: positions only; their derivatives are taken here.
    let mut outputs = Vec::new();
    if let Some((_, list)) = sec.outputs {
        let mut names: HashMap<String, Span> = HashMap::new();
        for o in list {
            let name = o.name.to_string();
            if names.insert(name.clone(), o.name.span()).is_some() {
                errors.push(syn::Error::new(
                    o.name.span(),
                    format!("output `{name}` is defined twice"),
                ));
            }
            let value = match parse_tokens(&mut pool, &scope, o.value.tokens.clone()) {
                Ok(v) => v,
                Err(e) => {
                    errors.push(e);
                    continue;
                }
            };
            let comps: Vec<(String, Id)> = match value {
                Value::Scalar(id) => vec![(name.clone(), id)],
                Value::Vector(v) => ["x", "y", "z"]
                    .iter()
                    .zip(v)
                    .map(|(c, id)| (format!("{name}.{c}"), id))
                    .collect(),
                Value::Matrix(_) => {
                    errors.push(syn::Error::new_spanned(
                        &o.value.tokens,
                        "an output must be a scalar or a vector, found a matrix",
                    ));
                    continue;
                }
            };
            let moving = comps.iter().any(|&(_, id)| {
                pool.any_symbol(id, &mut |s| {
                    let sym = pool.symbol(s);
                    sym.kind == SymbolKind::Coordinate && sym.order > 0
                })
            });
            if moving {
                errors.push(syn::Error::new_spanned(
                    &o.value.tokens,
                    "an output is a function of positions (coordinates, excitation, parameters); \
                     its velocity and acceleration are derived from it",
                ));
                continue;
            }
            let docs = docs_of(&o.attrs);
            for (cname, id) in comps {
                let v = pool.simplify(id);
                let d1 = pool.dt(v);
                let d1 = pool.simplify(d1);
                let d2 = pool.dt(d1);
                let d2 = pool.simplify(d2);
                outputs.push(OutputChannel {
                    name: cname,
                    docs: docs.clone(),
                    value: [v, d1, d2],
                });
            }
        }
    }

    let (Some(kinetic_id), false) = (kinetic_id, errors.any()) else {
        errors.finish()?;
        unreachable!("errors were recorded or the kinetic energy exists");
    };
    let kinetic_span = kinetic.map(|k| k.1.span).unwrap_or(def.name.span());
    let kinetic_tokens = kinetic.map(|k| k.1.tokens.clone()).unwrap_or_default();
    let tokens_of = |key: &str| {
        sec.energies
            .get(key)
            .map(|k| k.1.tokens.clone())
            .unwrap_or_else(|| kinetic_tokens.clone())
    };
    let system = MechanicalSystem {
        coordinates: coordinate_symbols.clone(),
        kinetic: kinetic_id,
        potential: potential_id.unwrap_or(pool.zero()),
        dissipation: dissipation_id,
        forces,
    };
    let derived = match pipeline::run(&mut pool, &system, &channel_symbols) {
        Ok(d) => d,
        Err(e) => {
            let tokens = match &e {
                DeriveError::Forbidden { energy, .. } => match *energy {
                    "potential energy" => tokens_of("potential"),
                    "dissipation function" => tokens_of("dissipation"),
                    _ => kinetic_tokens.clone(),
                },
                _ => kinetic_tokens.clone(),
            };
            return Err(syn::Error::new_spanned(tokens, e.to_string()));
        }
    };
    // The generated `mass_matrix(p, q)` has no base-motion input: a mass matrix that depends on
    // the excitation or on time is reported rather than emitted as code that cannot compile.
    for row in &derived.equations.mass {
        for &m in row {
            let mut bad = None;
            pool.any_symbol(m, &mut |s| {
                let sym = pool.symbol(s);
                if matches!(sym.kind, SymbolKind::Excitation | SymbolKind::Time) {
                    bad = Some(sym.source());
                }
                false
            });
            if let Some(b) = bad {
                return Err(syn::Error::new_spanned(
                    &kinetic_tokens,
                    format!(
                        "the mass matrix depends on `{b}`: the kinetic energy's quadratic part in \
                         the velocities must not depend on the excitation or on time"
                    ),
                ));
            }
        }
    }
    // Excitation derivatives beyond acceleration have no input in the generated code.
    for &r in &derived.equations.residual {
        let mut bad = None;
        pool.any_symbol(r, &mut |s| {
            let sym = pool.symbol(s);
            if sym.kind == SymbolKind::Excitation && sym.order > 2 {
                bad = Some(sym.source());
            }
            false
        });
        if let Some(b) = bad {
            return Err(syn::Error::new_spanned(
                &kinetic_tokens,
                format!("the equations contain `{b}`: only the position, velocity and acceleration of an excitation channel are inputs"),
            ));
        }
    }
    Ok(Built {
        pool,
        def,
        coordinates,
        parameters,
        excitation,
        coordinate_symbols,
        parameter_symbols,
        channel_symbols,
        system,
        derived,
        outputs,
        kinetic_span,
    })
}
