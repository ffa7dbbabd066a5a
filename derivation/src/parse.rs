//! Parser of the expression language, over `proc_macro2` token streams, usable both inside
//! the `lagrangian!` macro and at run time (from a string). The grammar is documented in
//! `docs/GRAMMAR.md`; in short, lowest to highest precedence:
//!
//! ```text
//! expr    := product (("+" | "-") product)*
//! product := unary (("*" | "/") unary)*
//! unary   := ("-" | "+") unary | power
//! power   := postfix ("^" exponent)?          (right associative)
//! exponent:= ("-" | "+")* postfix ("^" exponent)?   (a rational constant: 2, -1, (1/2))
//! postfix := primary ("." ("x" | "y" | "z"))*
//! primary := integer | float | name | name "(" args ")" | "(" expr ")" | "[" expr "," expr "," expr "]"
//! ```
//!
//! `^` binds tighter than unary minus (`-x^2 = -(x^2)`) and than `*`, unlike Rust's XOR, so
//! this is a precedence parser of its own rather than `syn::Expr`.

use std::collections::HashMap;

use proc_macro2::{Span, TokenStream};
use syn::parse::{ParseStream, Parser};
use syn::spanned::Spanned;
use syn::{Ident, LitFloat, LitInt, Token};

use crate::expr::{Id, Pool};
use crate::number::Rational;
use crate::symbol::{Symbol, SymbolKind};

/// A value of the language: a scalar expression or a 3-vector of them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Value {
    /// A scalar.
    Scalar(Id),
    /// A 3-vector (components in the moving frame's x, y, z).
    Vector([Id; 3]),
    /// A 3x3 matrix (row-major): rotation matrices, inertia tensors.
    Matrix([[Id; 3]; 3]),
}

/// What a name refers to.
#[derive(Debug, Clone)]
pub enum Binding {
    /// A declared symbol.
    Symbol(Symbol),
    /// A `let`-bound value.
    Value(Value),
}

/// Names visible to the parser.
#[derive(Debug, Clone, Default)]
pub struct Scope {
    names: HashMap<String, Binding>,
}

/// The built-in functions: name and number of arguments.
pub const FUNCTIONS: &[(&str, usize)] = &[
    ("sin", 1),
    ("cos", 1),
    ("tan", 1),
    ("exp", 1),
    ("ln", 1),
    ("sqrt", 1),
    ("dt", 1),
    ("dot", 2),
    ("cross", 2),
    ("norm", 1),
    ("rot_x", 1),
    ("rot_y", 1),
    ("rot_z", 1),
    ("transpose", 1),
    ("omega_body", 1),
    ("omega_space", 1),
    ("diag", 3),
    ("inertia", 6),
];

impl Scope {
    /// An empty scope.
    pub fn new() -> Scope {
        Scope::default()
    }

    /// Declares a symbol under its name.
    pub fn declare(&mut self, s: Symbol) {
        self.names.insert(s.name.clone(), Binding::Symbol(s));
    }

    /// Binds a name to a value (`let`).
    pub fn bind(&mut self, name: &str, v: Value) {
        self.names.insert(name.to_string(), Binding::Value(v));
    }

    /// Looks a name up.
    pub fn get(&self, name: &str) -> Option<&Binding> {
        self.names.get(name)
    }

    /// A scope of parameters, coordinates (rank = position) and excitations, plus time `t`.
    pub fn mechanics(params: &[&str], coords: &[&str], excitations: &[&str]) -> Scope {
        let mut s = Scope::new();
        for (i, p) in params.iter().enumerate() {
            s.declare(Symbol::parameter(p, i as u32));
        }
        for (i, c) in coords.iter().enumerate() {
            s.declare(Symbol::coordinate(c, i as u32));
        }
        for (i, e) in excitations.iter().enumerate() {
            s.declare(Symbol::excitation(e, i as u32));
        }
        s.declare(Symbol::time("t"));
        s
    }

    fn resolve(&self, pool: &mut Pool, name: &Ident) -> syn::Result<Value> {
        let text = name.to_string();
        match self.names.get(&text) {
            Some(Binding::Value(v)) => Ok(*v),
            Some(Binding::Symbol(s)) => Ok(Value::Scalar(pool.symbol_expr(s.clone()))),
            None => {
                if let Some(base) = text.strip_suffix("_0") {
                    if let Some(Binding::Symbol(s)) = self.names.get(base) {
                        if s.kind == SymbolKind::Coordinate {
                            return Ok(Value::Scalar(pool.symbol_expr(s.operating_point())));
                        }
                    }
                }
                if FUNCTIONS.iter().any(|(f, _)| *f == text) {
                    return Err(syn::Error::new(
                        name.span(),
                        format!("`{text}` is a function: write `{text}(...)`"),
                    ));
                }
                Err(syn::Error::new(
                    name.span(),
                    format!(
                        "unknown symbol `{text}`: declare it as a coordinate, parameter or \
                         excitation, or bind it with `let`"
                    ),
                ))
            }
        }
    }
}

struct Ctx<'a> {
    pool: &'a mut Pool,
    scope: &'a Scope,
}

/// Parses one expression from a token stream (the whole stream must be consumed).
pub fn parse_tokens(pool: &mut Pool, scope: &Scope, tokens: TokenStream) -> syn::Result<Value> {
    let mut ctx = Ctx { pool, scope };
    (|input: ParseStream| {
        let v = parse_value(input, &mut ctx)?;
        if !input.is_empty() {
            return Err(input.error("unexpected token after the end of the expression"));
        }
        Ok(v)
    })
    .parse2(tokens)
}

/// Parses an expression from a `ParseStream` (used by the model DSL parser).
pub fn parse_value(input: ParseStream, ctx_pool: &mut impl PoolScope) -> syn::Result<Value> {
    let (pool, scope) = ctx_pool.parts();
    let mut ctx = Ctx { pool, scope };
    sum(input, &mut ctx)
}

/// Access to the pool and scope while parsing.
pub trait PoolScope {
    /// The pool and the scope.
    fn parts(&mut self) -> (&mut Pool, &Scope);
}

impl PoolScope for Ctx<'_> {
    fn parts(&mut self) -> (&mut Pool, &Scope) {
        (self.pool, self.scope)
    }
}

impl PoolScope for (&mut Pool, &Scope) {
    fn parts(&mut self) -> (&mut Pool, &Scope) {
        (self.0, self.1)
    }
}

/// A parse error from text, with line and column (1-based).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TextError {
    /// What is wrong.
    pub message: String,
    /// Line of the offending token.
    pub line: usize,
    /// Column of the offending token.
    pub column: usize,
}

impl std::fmt::Display for TextError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: {}", self.line, self.column + 1, self.message)
    }
}

impl std::error::Error for TextError {}

impl From<syn::Error> for TextError {
    fn from(e: syn::Error) -> Self {
        let start = e.span().start();
        TextError {
            message: e.to_string(),
            line: start.line,
            column: start.column,
        }
    }
}

/// Parses a scalar expression from text.
pub fn parse_scalar(pool: &mut Pool, scope: &Scope, text: &str) -> Result<Id, TextError> {
    match parse_text(pool, scope, text)? {
        Value::Scalar(id) => Ok(id),
        other => Err(TextError {
            message: format!(
                "expected a scalar expression, found a {}",
                other.kind_name()
            ),
            line: 1,
            column: 0,
        }),
    }
}

/// Parses a value (scalar or vector) from text.
pub fn parse_text(pool: &mut Pool, scope: &Scope, text: &str) -> Result<Value, TextError> {
    let tokens: TokenStream = text.parse().map_err(|e: proc_macro2::LexError| TextError {
        message: format!("cannot tokenize: {e}"),
        line: e.span().start().line,
        column: e.span().start().column,
    })?;
    Ok(parse_tokens(pool, scope, tokens)?)
}

fn scalar(v: Value, span: Span, what: &str) -> syn::Result<Id> {
    match v {
        Value::Scalar(id) => Ok(id),
        other => Err(syn::Error::new(
            span,
            format!("{what} needs a scalar here, found a {}", other.kind_name()),
        )),
    }
}

impl Value {
    /// `scalar`, `vector` or `matrix`.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Value::Scalar(_) => "scalar",
            Value::Vector(_) => "vector",
            Value::Matrix(_) => "matrix",
        }
    }

    fn map(self, f: &mut impl FnMut(Id) -> Id) -> Value {
        match self {
            Value::Scalar(a) => Value::Scalar(f(a)),
            Value::Vector(v) => Value::Vector(v.map(&mut *f)),
            Value::Matrix(m) => Value::Matrix(m.map(|r| r.map(&mut *f))),
        }
    }
}

fn sum(input: ParseStream, ctx: &mut Ctx) -> syn::Result<Value> {
    let mut acc = product(input, ctx)?;
    loop {
        let negate = if input.peek(Token![+]) {
            input.parse::<Token![+]>()?;
            false
        } else if input.peek(Token![-]) {
            input.parse::<Token![-]>()?;
            true
        } else {
            return Ok(acc);
        };
        let span = input.span();
        let rhs = product(input, ctx)?;
        let rhs = if negate {
            negate_value(ctx.pool, rhs)
        } else {
            rhs
        };
        acc = match (acc, rhs) {
            (Value::Scalar(a), Value::Scalar(b)) => Value::Scalar(ctx.pool.add(a, b)),
            (Value::Vector(a), Value::Vector(b)) => {
                Value::Vector([0, 1, 2].map(|i| ctx.pool.add(a[i], b[i])))
            }
            (Value::Matrix(a), Value::Matrix(b)) => {
                Value::Matrix([0, 1, 2].map(|i| [0, 1, 2].map(|j| ctx.pool.add(a[i][j], b[i][j]))))
            }
            (a, b) => {
                // at the right operand: a span joined with the sum's start exists only
                // outside the compiler or on nightly, and a model file's error points where
                // the macro's does
                return Err(syn::Error::new(
                    span,
                    format!("cannot add a {} and a {}", a.kind_name(), b.kind_name()),
                ));
            }
        };
    }
}

fn negate_value(pool: &mut Pool, v: Value) -> Value {
    v.map(&mut |c| pool.neg(c))
}

fn matmul(p: &mut Pool, a: [[Id; 3]; 3], b: [[Id; 3]; 3]) -> [[Id; 3]; 3] {
    [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            let t: Vec<Id> = (0..3).map(|k| p.mul(a[i][k], b[k][j])).collect();
            p.sum(t)
        })
    })
}

fn matvec(p: &mut Pool, a: [[Id; 3]; 3], v: [Id; 3]) -> [Id; 3] {
    [0, 1, 2].map(|i| crate::vector::dot(p, a[i], v))
}

fn transpose(a: [[Id; 3]; 3]) -> [[Id; 3]; 3] {
    [0, 1, 2].map(|i| [0, 1, 2].map(|j| a[j][i]))
}

/// Rotation by `angle` about axis 0 (x), 1 (y) or 2 (z): the matrix taking body-frame
/// components to moving-frame components.
pub fn rotation(p: &mut Pool, axis: usize, angle: Id) -> [[Id; 3]; 3] {
    let (c, s) = (p.cos(angle), p.sin(angle));
    let ns = p.neg(s);
    let (o, z) = (p.one(), p.zero());
    match axis {
        0 => [[o, z, z], [z, c, ns], [z, s, c]],
        1 => [[c, z, s], [z, o, z], [ns, z, c]],
        _ => [[c, ns, z], [s, c, z], [z, z, o]],
    }
}

/// Angular velocity of a rotation matrix `R(t)`: in the body frame (`R^T R'`, `body = true`)
/// or in the moving frame (`R' R^T`), read off the skew-symmetric matrix and simplified.
pub fn angular_velocity(p: &mut Pool, r: [[Id; 3]; 3], body: bool) -> [Id; 3] {
    let rd = r.map(|row| row.map(|e| p.dt(e)));
    let w = if body {
        matmul(p, transpose(r), rd)
    } else {
        matmul(p, rd, transpose(r))
    };
    [w[2][1], w[0][2], w[1][0]].map(|e| p.simplify(e))
}

fn product(input: ParseStream, ctx: &mut Ctx) -> syn::Result<Value> {
    let mut acc = unary(input, ctx)?;
    loop {
        let divide = if input.peek(Token![*]) {
            input.parse::<Token![*]>()?;
            false
        } else if input.peek(Token![/]) {
            input.parse::<Token![/]>()?;
            true
        } else {
            return Ok(acc);
        };
        let span = input.span();
        let rhs = unary(input, ctx)?;
        let p = &mut *ctx.pool;
        // Reported here, at the divisor, rather than as the pool's sticky error, which only
        // surfaces after the derivation and can point at no better than the whole energy.
        if divide && matches!(rhs, Value::Scalar(b) if b == p.zero()) {
            return Err(syn::Error::new(
                span,
                "division by zero: the divisor is exactly 0",
            ));
        }
        acc = match (acc, rhs, divide) {
            (Value::Scalar(a), Value::Scalar(b), false) => Value::Scalar(p.mul(a, b)),
            (Value::Scalar(a), Value::Scalar(b), true) => Value::Scalar(p.div(a, b)),
            (Value::Scalar(s), v, false) | (v, Value::Scalar(s), false) => {
                v.map(&mut |c| p.mul(s, c))
            }
            (v, Value::Scalar(s), true) => v.map(&mut |c| p.div(c, s)),
            (_, other, true) => {
                return Err(syn::Error::new(
                    span,
                    format!("cannot divide by a {}", other.kind_name()),
                ));
            }
            (Value::Matrix(a), Value::Matrix(b), false) => Value::Matrix(matmul(p, a, b)),
            (Value::Matrix(a), Value::Vector(v), false) => Value::Vector(matvec(p, a, v)),
            (Value::Vector(_), Value::Vector(_), false) => {
                return Err(syn::Error::new(
                    span,
                    "cannot multiply two vectors with `*`: use `dot(a, b)` or `cross(a, b)`",
                ));
            }
            (a, b, false) => {
                return Err(syn::Error::new(
                    span,
                    format!(
                        "a {} times a {} is not defined (for a row vector times a matrix \
                         write `transpose(m) * v`)",
                        a.kind_name(),
                        b.kind_name()
                    ),
                ));
            }
        };
    }
}

fn unary(input: ParseStream, ctx: &mut Ctx) -> syn::Result<Value> {
    if input.peek(Token![-]) {
        input.parse::<Token![-]>()?;
        let v = unary(input, ctx)?;
        return Ok(negate_value(ctx.pool, v));
    }
    if input.peek(Token![+]) {
        input.parse::<Token![+]>()?;
        return unary(input, ctx);
    }
    power(input, ctx)
}

fn power(input: ParseStream, ctx: &mut Ctx) -> syn::Result<Value> {
    let base_span = input.span();
    let base = postfix(input, ctx)?;
    if !input.peek(Token![^]) {
        return Ok(base);
    }
    let caret: Token![^] = input.parse()?;
    let exp_span = input.span();
    let e = exponent(input, ctx)?;
    let b = scalar(base, base_span, "`^`")?;
    let e = scalar(e, exp_span, "an exponent")?;
    match ctx.pool.as_number(e) {
        Some(crate::Number::Rational(r)) => Ok(Value::Scalar(ctx.pool.pow(b, r))),
        Some(crate::Number::Float(x)) => Err(syn::Error::new(
            exp_span,
            format!("exponent `{x}` is a float: powers take exact rational exponents such as 2, -1 or (1/2)"),
        )),
        None => Err(syn::Error::new(
            caret.span(),
            "exponent must be a rational constant (e.g. 2, -1 or (1/2)); use exp and ln for symbolic powers",
        )),
    }
}

fn exponent(input: ParseStream, ctx: &mut Ctx) -> syn::Result<Value> {
    if input.peek(Token![-]) {
        input.parse::<Token![-]>()?;
        let v = exponent(input, ctx)?;
        return Ok(negate_value(ctx.pool, v));
    }
    if input.peek(Token![+]) {
        input.parse::<Token![+]>()?;
        return exponent(input, ctx);
    }
    power(input, ctx)
}

fn postfix(input: ParseStream, ctx: &mut Ctx) -> syn::Result<Value> {
    let mut v = primary(input, ctx)?;
    while input.peek(Token![.]) {
        input.parse::<Token![.]>()?;
        let comp: Ident = input.parse()?;
        let idx = match comp.to_string().as_str() {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            other => {
                return Err(syn::Error::new(
                    comp.span(),
                    format!("unknown component `.{other}`: vectors have `.x`, `.y` and `.z`"),
                ))
            }
        };
        v = match v {
            Value::Vector(c) => Value::Scalar(c[idx]),
            other => {
                return Err(syn::Error::new(
                    comp.span(),
                    format!(
                        "a component `.x`/`.y`/`.z` needs a vector, found a {}",
                        other.kind_name()
                    ),
                ))
            }
        };
    }
    Ok(v)
}

fn args(input: ParseStream, ctx: &mut Ctx) -> syn::Result<Vec<(Value, Span)>> {
    let content;
    syn::parenthesized!(content in input);
    let mut out = Vec::new();
    while !content.is_empty() {
        let span = content.span();
        out.push((sum(&content, ctx)?, span));
        if content.is_empty() {
            break;
        }
        content.parse::<Token![,]>()?;
    }
    Ok(out)
}

fn primary(input: ParseStream, ctx: &mut Ctx) -> syn::Result<Value> {
    if input.peek(LitInt) {
        let lit: LitInt = input.parse()?;
        if !lit.suffix().is_empty() {
            return Err(syn::Error::new(
                lit.span(),
                "numeric literals take no type suffix",
            ));
        }
        let n: i64 = lit
            .base10_parse()
            .map_err(|_| syn::Error::new(lit.span(), "integer literal does not fit in 64 bits"))?;
        return Ok(Value::Scalar(ctx.pool.rational(Rational::integer(n))));
    }
    if input.peek(LitFloat) {
        let lit: LitFloat = input.parse()?;
        if !lit.suffix().is_empty() {
            return Err(syn::Error::new(
                lit.span(),
                "numeric literals take no type suffix",
            ));
        }
        let x: f64 = lit.base10_parse()?;
        if !x.is_finite() {
            return Err(syn::Error::new(lit.span(), "float literal is not finite"));
        }
        return Ok(Value::Scalar(ctx.pool.float(x)));
    }
    if input.peek(syn::token::Paren) {
        let content;
        syn::parenthesized!(content in input);
        let v = sum(&content, ctx)?;
        if !content.is_empty() {
            return Err(content.error("expected `)`"));
        }
        return Ok(v);
    }
    if input.peek(syn::token::Bracket) {
        let content;
        let bracket = syn::bracketed!(content in input);
        let mut comps: Vec<(Value, Span)> = Vec::new();
        while !content.is_empty() {
            let span = content.span();
            comps.push((sum(&content, ctx)?, span));
            if content.is_empty() {
                break;
            }
            content.parse::<Token![,]>()?;
        }
        if comps.len() != 3 {
            return Err(syn::Error::new(
                bracket.span.join(),
                format!("a vector has 3 components, found {}", comps.len()),
            ));
        }
        // `[[a, b, c], [d, e, f], [g, h, i]]` is a matrix given by its rows.
        if let Value::Vector(_) = comps[0].0 {
            let mut rows = [[ctx.pool.zero(); 3]; 3];
            for (i, (v, span)) in comps.iter().enumerate() {
                match v {
                    Value::Vector(r) => rows[i] = *r,
                    other => {
                        return Err(syn::Error::new(
                            *span,
                            format!(
                                "a matrix row must be a vector, found a {}",
                                other.kind_name()
                            ),
                        ))
                    }
                }
            }
            return Ok(Value::Matrix(rows));
        }
        let mut ids = [ctx.pool.zero(); 3];
        for (i, (v, span)) in comps.into_iter().enumerate() {
            ids[i] = scalar(v, span, "a vector component")?;
        }
        return Ok(Value::Vector(ids));
    }
    if input.peek(Ident) {
        let name: Ident = input.parse()?;
        if input.peek(syn::token::Paren) {
            return call(input, ctx, &name);
        }
        return ctx.scope.resolve(ctx.pool, &name);
    }
    Err(input.error("expected a number, a name, a function call, `(` or `[`"))
}

fn call(input: ParseStream, ctx: &mut Ctx, name: &Ident) -> syn::Result<Value> {
    let text = name.to_string();
    let arity = match FUNCTIONS.iter().find(|(f, _)| *f == text) {
        Some(&(_, n)) => n,
        None => {
            let known: Vec<&str> = FUNCTIONS.iter().map(|(f, _)| *f).collect();
            return Err(syn::Error::new(
                name.span(),
                format!(
                    "unsupported function `{text}`: expected one of {}",
                    known.join(", ")
                ),
            ));
        }
    };
    let a = args(input, ctx)?;
    if a.len() != arity {
        return Err(syn::Error::new(
            name.span(),
            format!("`{text}` takes {arity} argument(s), found {}", a.len()),
        ));
    }
    let p = &mut *ctx.pool;
    let unary_scalar = |p: &mut Pool, f: fn(&mut Pool, Id) -> Id| -> syn::Result<Value> {
        let x = scalar(a[0].0, a[0].1, &format!("`{text}`"))?;
        Ok(Value::Scalar(f(p, x)))
    };
    match text.as_str() {
        "sin" => unary_scalar(p, Pool::sin),
        "cos" => unary_scalar(p, Pool::cos),
        "tan" => unary_scalar(p, Pool::tan),
        "exp" => unary_scalar(p, Pool::exp),
        "ln" => unary_scalar(p, Pool::ln),
        "sqrt" => unary_scalar(p, Pool::sqrt),
        "dt" => Ok(a[0].0.map(&mut |c| p.dt(c))),
        "rot_x" | "rot_y" | "rot_z" => {
            let angle = scalar(a[0].0, a[0].1, &format!("`{text}`"))?;
            let axis = match text.as_str() {
                "rot_x" => 0,
                "rot_y" => 1,
                _ => 2,
            };
            Ok(Value::Matrix(rotation(p, axis, angle)))
        }
        "transpose" | "omega_body" | "omega_space" => match a[0].0 {
            Value::Matrix(m) => Ok(match text.as_str() {
                "transpose" => Value::Matrix(transpose(m)),
                "omega_body" => Value::Vector(angular_velocity(p, m, true)),
                _ => Value::Vector(angular_velocity(p, m, false)),
            }),
            other => Err(syn::Error::new(
                a[0].1,
                format!("`{text}` needs a matrix, found a {}", other.kind_name()),
            )),
        },
        "diag" | "inertia" => {
            let mut xs = Vec::new();
            for (v, span) in &a {
                xs.push(scalar(*v, *span, &format!("`{text}`"))?);
            }
            let z = p.zero();
            Ok(Value::Matrix(if text == "diag" {
                [[xs[0], z, z], [z, xs[1], z], [z, z, xs[2]]]
            } else {
                // inertia(ixx, iyy, izz, ixy, ixz, iyz): the tensor with products of inertia
                // entering with a minus sign (Appendix A's [I]).
                let (nxy, nxz, nyz) = (p.neg(xs[3]), p.neg(xs[4]), p.neg(xs[5]));
                [[xs[0], nxy, nxz], [nxy, xs[1], nyz], [nxz, nyz, xs[2]]]
            }))
        }
        "norm" => match a[0].0 {
            Value::Vector(v) => {
                let d = crate::vector::dot(p, v, v);
                Ok(Value::Scalar(p.sqrt(d)))
            }
            other => Err(syn::Error::new(
                a[0].1,
                format!("`norm` needs a vector, found a {}", other.kind_name()),
            )),
        },
        "dot" | "cross" => match (a[0].0, a[1].0) {
            (Value::Vector(u), Value::Vector(v)) => Ok(if text == "dot" {
                Value::Scalar(crate::vector::dot(p, u, v))
            } else {
                Value::Vector(crate::vector::cross(p, u, v))
            }),
            _ => Err(syn::Error::new(
                name.span(),
                format!("`{text}` needs two vectors"),
            )),
        },
        _ => unreachable!("every name in FUNCTIONS is handled"),
    }
}
