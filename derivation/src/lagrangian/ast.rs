//! The typed model of a `lagrangian!` input, and its parser. Expressions are kept as token
//! streams here (their spans point at the user's code); they are parsed by
//! [`crate::parse`] once every name is known.
//!
//! ```text
//! model      := attr* vis? Ident "{" item* "}"
//! item       := "coordinates" "{" decl,* "}"
//!             | "parameters"  "{" decl,* "}"
//!             | "excitation"  "{" decl,* "}"
//!             | "let" Ident "=" expr ";"
//!             | ("kinetic" | "potential" | "dissipation") "=" expr ";"
//!             | "forces"  "{" (Ident ":" expr),* "}"
//!             | "outputs" "{" (attr* Ident ("[" unit-tokens "]")? "=" expr),* "}"
//!             | "operating_point" "{" (Ident "=" expr),* "}"   (constants; coordinates only)
//!             | "generate" "{" Ident,* "}"     (optional generated items: `sensitivities`)
//! decl       := attr* Ident ("[" unit-tokens "]")? ((">" | ">=") "0")? ("=" default)?
//!               ("tex" LitStr)?
//! default    := expr (a constant: numbers and functions of numbers; parameters only)
//! ```

use proc_macro2::{Span, TokenStream, TokenTree};
use syn::parse::{Parse, ParseStream};
use syn::{braced, bracketed, Attribute, Ident, Token, Visibility};

mod kw {
    syn::custom_keyword!(coordinates);
    syn::custom_keyword!(parameters);
    syn::custom_keyword!(excitation);
    syn::custom_keyword!(kinetic);
    syn::custom_keyword!(potential);
    syn::custom_keyword!(dissipation);
    syn::custom_keyword!(forces);
    syn::custom_keyword!(outputs);
    syn::custom_keyword!(tex);
    syn::custom_keyword!(generate);
    syn::custom_keyword!(operating_point);
}

/// A sign constraint on a parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Bound {
    /// `> 0`.
    Positive,
    /// `>= 0`.
    NonNegative,
}

/// `attr* name [unit] > 0 = default tex "..."`: a declared coordinate, parameter or excitation
/// channel (bound and default for parameters only).
#[derive(Debug, Clone)]
pub struct Decl {
    /// Doc comments and other attributes.
    pub attrs: Vec<Attribute>,
    /// The name.
    pub name: Ident,
    /// Unit, as written between brackets (e.g. `kg * m^2`).
    pub unit: Option<String>,
    /// Sign constraint checked by the generated validation.
    pub bound: Option<Bound>,
    /// Default value (`= 0`), a constant expression; only parameters may have one. Checked
    /// against the bound at compile time.
    pub default: Option<Expr>,
    /// LaTeX form for printed equations (`tex "L_{N}"`).
    pub tex: Option<String>,
}

/// An expression, kept as tokens with the span of its first token.
#[derive(Debug, Clone)]
pub struct Expr {
    /// The tokens.
    pub tokens: TokenStream,
    /// Span of the whole expression (first token).
    pub span: Span,
}

/// Which energy an assignment defines.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EnergyKind {
    /// `kinetic = ...;`
    Kinetic,
    /// `potential = ...;`
    Potential,
    /// `dissipation = ...;` (Rayleigh function)
    Dissipation,
}

impl EnergyKind {
    /// The keyword.
    pub fn keyword(self) -> &'static str {
        match self {
            EnergyKind::Kinetic => "kinetic",
            EnergyKind::Potential => "potential",
            EnergyKind::Dissipation => "dissipation",
        }
    }
}

/// A named output quantity (`attr* name [unit] = expr`).
#[derive(Debug, Clone)]
pub struct Output {
    /// Doc comments.
    pub attrs: Vec<Attribute>,
    /// Name.
    pub name: Ident,
    /// Unit, as written between brackets (documentation, like every unit).
    pub unit: Option<String>,
    /// Scalar or vector expression of coordinates, parameters and excitation.
    pub value: Expr,
}

/// One item of the model body.
#[derive(Debug, Clone)]
pub enum Item {
    /// `coordinates { ... }`
    Coordinates(Span, Vec<Decl>),
    /// `parameters { ... }`
    Parameters(Span, Vec<Decl>),
    /// `excitation { ... }`
    Excitation(Span, Vec<Decl>),
    /// `let name = expr;`
    Let(Ident, Expr),
    /// `kinetic = expr;` and friends.
    Energy(EnergyKind, Span, Expr),
    /// `forces { q: expr, ... }`
    Forces(Span, Vec<(Ident, Expr)>),
    /// `outputs { ... }`
    Outputs(Span, Vec<Output>),
    /// `generate { sensitivities }`: optional generated items, checked by name in
    /// [`super::check`].
    Generate(Span, Vec<Ident>),
    /// `operating_point { q = expr, ... }`: the default operating point, a constant per listed
    /// coordinate (checked in [`super::check`]).
    OperatingPoint(Span, Vec<(Ident, Expr)>),
}

/// A whole model definition.
#[derive(Debug, Clone)]
pub struct LagrangianDef {
    /// Doc comments and attributes of the model.
    pub attrs: Vec<Attribute>,
    /// Visibility of the generated items.
    pub vis: Visibility,
    /// Model name (the generated type).
    pub name: Ident,
    /// Body items, in order.
    pub items: Vec<Item>,
}

fn expr_until_semicolon(input: ParseStream) -> syn::Result<Expr> {
    let span = input.span();
    let mut tokens = TokenStream::new();
    while !input.is_empty() && !input.peek(Token![;]) {
        let t: TokenTree = input.parse()?;
        tokens.extend([t]);
    }
    if tokens.is_empty() {
        return Err(syn::Error::new(span, "expected an expression"));
    }
    input.parse::<Token![;]>()?;
    Ok(Expr { tokens, span })
}

fn expr_until_comma(input: ParseStream) -> syn::Result<Expr> {
    let span = input.span();
    let mut tokens = TokenStream::new();
    while !input.is_empty() && !input.peek(Token![,]) {
        let t: TokenTree = input.parse()?;
        tokens.extend([t]);
    }
    if tokens.is_empty() {
        return Err(syn::Error::new(span, "expected an expression"));
    }
    if input.peek(Token![,]) {
        input.parse::<Token![,]>()?;
    }
    Ok(Expr { tokens, span })
}

/// `[unit tokens]`, if present, as text.
fn unit(input: ParseStream) -> syn::Result<Option<String>> {
    if !input.peek(syn::token::Bracket) {
        return Ok(None);
    }
    let content;
    bracketed!(content in input);
    let t: TokenStream = content.parse()?;
    Ok(Some(t.to_string()))
}

impl Parse for Decl {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let name: Ident = input.parse()?;
        let unit = unit(input)?;
        let bound = if input.peek(Token![>=]) {
            input.parse::<Token![>=]>()?;
            zero_literal(input)?;
            Some(Bound::NonNegative)
        } else if input.peek(Token![>]) {
            input.parse::<Token![>]>()?;
            zero_literal(input)?;
            Some(Bound::Positive)
        } else {
            None
        };
        let default = if input.peek(Token![=]) {
            input.parse::<Token![=]>()?;
            Some(default_value(input)?)
        } else {
            None
        };
        let tex = if input.peek(kw::tex) {
            input.parse::<kw::tex>()?;
            let lit: syn::LitStr = input.parse()?;
            Some(lit.value())
        } else {
            None
        };
        Ok(Decl {
            attrs,
            name,
            unit,
            bound,
            default,
            tex,
        })
    }
}

/// The tokens of a default value: up to the `,` ending the declaration or its `tex`.
fn default_value(input: ParseStream) -> syn::Result<Expr> {
    let span = input.span();
    let mut tokens = TokenStream::new();
    while !input.is_empty() && !input.peek(Token![,]) && !input.peek(kw::tex) {
        let t: TokenTree = input.parse()?;
        tokens.extend([t]);
    }
    if tokens.is_empty() {
        return Err(syn::Error::new(
            span,
            "expected a default value after `=`, such as `= 0`",
        ));
    }
    Ok(Expr { tokens, span })
}

fn zero_literal(input: ParseStream) -> syn::Result<()> {
    let lit: syn::LitInt = input.parse()?;
    if lit.base10_digits() != "0" {
        return Err(syn::Error::new(
            lit.span(),
            "only the bounds `> 0` and `>= 0` are supported",
        ));
    }
    Ok(())
}

fn decls(input: ParseStream) -> syn::Result<Vec<Decl>> {
    let content;
    braced!(content in input);
    let list = content.parse_terminated(Decl::parse, Token![,])?;
    Ok(list.into_iter().collect())
}

impl Parse for Item {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let look = input.lookahead1();
        if look.peek(kw::coordinates) {
            let k: kw::coordinates = input.parse()?;
            Ok(Item::Coordinates(k.span, decls(input)?))
        } else if look.peek(kw::parameters) {
            let k: kw::parameters = input.parse()?;
            Ok(Item::Parameters(k.span, decls(input)?))
        } else if look.peek(kw::excitation) {
            let k: kw::excitation = input.parse()?;
            Ok(Item::Excitation(k.span, decls(input)?))
        } else if look.peek(Token![let]) {
            input.parse::<Token![let]>()?;
            let name: Ident = input.parse()?;
            input.parse::<Token![=]>()?;
            Ok(Item::Let(name, expr_until_semicolon(input)?))
        } else if look.peek(kw::kinetic) || look.peek(kw::potential) || look.peek(kw::dissipation) {
            let (kind, span) = if input.peek(kw::kinetic) {
                (EnergyKind::Kinetic, input.parse::<kw::kinetic>()?.span)
            } else if input.peek(kw::potential) {
                (EnergyKind::Potential, input.parse::<kw::potential>()?.span)
            } else {
                (
                    EnergyKind::Dissipation,
                    input.parse::<kw::dissipation>()?.span,
                )
            };
            input.parse::<Token![=]>()?;
            Ok(Item::Energy(kind, span, expr_until_semicolon(input)?))
        } else if look.peek(kw::forces) {
            let k: kw::forces = input.parse()?;
            let content;
            braced!(content in input);
            let mut list = Vec::new();
            while !content.is_empty() {
                let q: Ident = content.parse()?;
                content.parse::<Token![:]>()?;
                list.push((q, expr_until_comma(&content)?));
            }
            Ok(Item::Forces(k.span, list))
        } else if look.peek(kw::outputs) {
            let k: kw::outputs = input.parse()?;
            let content;
            braced!(content in input);
            let mut list = Vec::new();
            while !content.is_empty() {
                let attrs = content.call(Attribute::parse_outer)?;
                let name: Ident = content.parse()?;
                let unit = unit(&content)?;
                content.parse::<Token![=]>()?;
                list.push(Output {
                    attrs,
                    name,
                    unit,
                    value: expr_until_comma(&content)?,
                });
            }
            Ok(Item::Outputs(k.span, list))
        } else if look.peek(kw::operating_point) {
            let k: kw::operating_point = input.parse()?;
            let content;
            braced!(content in input);
            let mut list = Vec::new();
            while !content.is_empty() {
                let q: Ident = content.parse()?;
                content.parse::<Token![=]>()?;
                list.push((q, expr_until_comma(&content)?));
            }
            Ok(Item::OperatingPoint(k.span, list))
        } else if look.peek(kw::generate) {
            let k: kw::generate = input.parse()?;
            let content;
            braced!(content in input);
            let list = content.parse_terminated(Ident::parse, Token![,])?;
            Ok(Item::Generate(k.span, list.into_iter().collect()))
        } else {
            Err(look.error())
        }
    }
}

impl Parse for LagrangianDef {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        let name: Ident = input.parse()?;
        let content;
        braced!(content in input);
        let mut items = Vec::new();
        while !content.is_empty() {
            items.push(content.parse()?);
        }
        if !input.is_empty() {
            return Err(input.error("expected one model per `lagrangian!` invocation"));
        }
        Ok(LagrangianDef {
            attrs,
            vis,
            name,
            items,
        })
    }
}
