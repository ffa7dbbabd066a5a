//! Models from text files, derived at run time by the same pipeline the macro runs
//! (parse -> check -> derive, [`super::build`]), with the macro's errors located in the file
//! and rendered as rustc renders them ([`Diagnostics`]).
//!
//! A model file holds either
//! - one bare definition, the text between the braces of `lagrangian! { ... }`: attributes
//!   and doc comments, an optional `pub`, the name and the body (`//!` comments before it
//!   are allowed); or
//! - Rust source with top-level `lagrangian! { ... }` invocations (as the files of
//!   `model/src/models/` are): the one named by the caller, or the only one.
//!
//! An error whose span is the macro's call site (`Span::call_site()`) points where rustc
//! points it: at the whole `lagrangian! { ... }` invocation of a Rust file, at line 1,
//! column 1 of a bare definition.

mod diagnostic;
mod lex;

use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};

pub use diagnostic::{Diagnostic, Diagnostics};

use super::ast::LagrangianDef;
use super::derive::Built;

/// How the spans of one file map to lines and columns.
struct Context<'a> {
    path: &'a str,
    text: &'a str,
    /// A span of this file's tokens: a span that does not join with it is not in the file
    /// (the call site, or a span made by the pipeline).
    anchor: Option<Span>,
    /// Where a call-site error points: `(line, column)` of its start and its end (1-based,
    /// the end exclusive).
    call_site: ((usize, usize), (usize, usize)),
}

impl Context<'_> {
    fn position(&self, span: Span) -> ((usize, usize), (usize, usize)) {
        match self.anchor.and_then(|a| span.join(a)) {
            Some(_) => {
                let (s, e) = (span.start(), span.end());
                ((s.line, s.column + 1), (e.line, e.column + 1))
            }
            None => self.call_site,
        }
    }

    fn diagnostic(&self, message: String, span: Span) -> Diagnostic {
        let (start, end) = self.position(span);
        Diagnostic::at(message, self.path, self.text, start, end)
    }

    fn one(&self, message: String, span: Span) -> Diagnostics {
        Diagnostics {
            items: vec![self.diagnostic(message, span)],
        }
    }

    /// Every message of a (combined) `syn::Error`, each at its own span.
    fn errors(&self, e: syn::Error) -> Diagnostics {
        Diagnostics {
            items: e
                .into_iter()
                .map(|e| self.diagnostic(e.to_string(), e.span()))
                .collect(),
        }
    }
}

/// A top-level `lagrangian! { ... }` of a Rust file.
struct Invocation {
    /// The tokens between its delimiters.
    tokens: TokenStream,
    /// The model's name, if its definition starts as one does.
    name: Option<String>,
    /// The `lagrangian` identifier.
    ident: Span,
    /// Its first token (of the macro's path) and its group: the call site.
    start: Span,
    end: Span,
}

fn is_punct(t: Option<&TokenTree>, c: char) -> bool {
    matches!(t, Some(TokenTree::Punct(p)) if p.as_char() == c)
}

/// The name a definition starts with: after its attributes and visibility.
fn model_name(tokens: &TokenStream) -> Option<String> {
    let mut it = tokens.clone().into_iter().peekable();
    loop {
        match it.next()? {
            TokenTree::Punct(p) if p.as_char() == '#' => {
                it.next();
            }
            TokenTree::Ident(i) if i == "pub" => {
                if matches!(it.peek(), Some(TokenTree::Group(g)) if g.delimiter() == Delimiter::Parenthesis)
                {
                    it.next();
                }
            }
            TokenTree::Ident(i) => return Some(i.to_string()),
            _ => return None,
        }
    }
}

/// The top-level `lagrangian!` invocations (`lagrangian! { .. }`, also through a path such as
/// `model::lagrangian!`).
fn invocations(tokens: &TokenStream) -> Vec<Invocation> {
    let trees: Vec<TokenTree> = tokens.clone().into_iter().collect();
    let mut found = Vec::new();
    for i in 0..trees.len() {
        let (TokenTree::Ident(id), Some(TokenTree::Group(g))) = (&trees[i], trees.get(i + 2))
        else {
            continue;
        };
        if id != "lagrangian" || !is_punct(trees.get(i + 1), '!') {
            continue;
        }
        // the path before it: `a::b::lagrangian` or `::a::lagrangian`
        let mut s = i;
        while s >= 2 && is_punct(trees.get(s - 1), ':') && is_punct(trees.get(s - 2), ':') {
            s -= 2;
            if s >= 1 && matches!(trees[s - 1], TokenTree::Ident(_)) {
                s -= 1;
            } else {
                break;
            }
        }
        found.push(Invocation {
            tokens: g.stream(),
            name: model_name(&g.stream()),
            ident: id.span(),
            start: trees[s].span(),
            end: g.span(),
        });
    }
    found
}

/// Keywords that start a Rust item: a file starting with one is Rust source, not a bare
/// definition.
const RUST_ITEMS: &[&str] = &[
    "use",
    "fn",
    "mod",
    "struct",
    "enum",
    "impl",
    "const",
    "static",
    "trait",
    "type",
    "extern",
    "macro_rules",
];

/// The tokens after the file's inner attributes (`//!` comments, `#![...]`).
fn without_inner_attributes(tokens: TokenStream) -> TokenStream {
    let trees: Vec<TokenTree> = tokens.into_iter().collect();
    let mut k = 0;
    while is_punct(trees.get(k), '#')
        && is_punct(trees.get(k + 1), '!')
        && matches!(trees.get(k + 2), Some(TokenTree::Group(g)) if g.delimiter() == Delimiter::Bracket)
    {
        k += 3;
    }
    trees.into_iter().skip(k).collect()
}

/// The definition chosen from the file, and the context that locates its spans.
fn parse<'a>(
    path: &'a str,
    text: &'a str,
    name: Option<&str>,
) -> Result<(LagrangianDef, Context<'a>), Diagnostics> {
    // rustc skips a byte order mark, and counts no column for it
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut cx = Context {
        path,
        text,
        anchor: None,
        call_site: ((1, 1), (1, 1)),
    };
    let at_start = |cx: &Context, message: String| Diagnostics {
        items: vec![Diagnostic::at(message, cx.path, cx.text, (1, 1), (1, 1))],
    };
    if text.len() > lex::MAX_FILE_BYTES {
        return Err(at_start(
            &cx,
            format!(
                "the file is {} bytes long, more than the {} a model file may be",
                text.len(),
                lex::MAX_FILE_BYTES
            ),
        ));
    }
    let tokens = match lex::tokens(text) {
        Ok(t) => t,
        Err(f) => {
            let before = &text[..f.offset];
            let line = before.matches('\n').count() + 1;
            let column = before.rsplit('\n').next().unwrap_or("").chars().count() + 1;
            return Err(Diagnostics {
                items: vec![Diagnostic::at(
                    f.message,
                    path,
                    text,
                    (line, column),
                    (line, column + 1),
                )],
            });
        }
    };
    cx.anchor = tokens.clone().into_iter().next().map(|t| t.span());
    if let Some((message, span)) = lex::too_deep(&tokens) {
        return Err(cx.one(message, span));
    }
    let found = invocations(&tokens);
    let tokens = if found.is_empty() {
        // a bare definition
        let tokens = without_inner_attributes(tokens);
        match tokens.clone().into_iter().next() {
            None => {
                return Err(at_start(
                    &cx,
                    "the file holds no model: expected a definition (`Name { coordinates { \
                     ... } ... }`) or `lagrangian! { ... }` invocations"
                        .to_string(),
                ))
            }
            Some(TokenTree::Ident(i)) if RUST_ITEMS.iter().any(|k| i == k) => {
                return Err(cx.one(
                    "this Rust file has no top-level `lagrangian! { ... }` invocation".into(),
                    i.span(),
                ))
            }
            Some(_) => tokens,
        }
    } else {
        let chosen = match name {
            Some(n) => match found.iter().find(|i| i.name.as_deref() == Some(n)) {
                Some(i) => i,
                None => {
                    // the model asked for may be one that does not parse: report why
                    if let Some(broken) = found.iter().find(|i| i.name.is_none()) {
                        cx.call_site = span_position(&cx, broken.start, broken.end);
                        let e = syn::parse2::<LagrangianDef>(broken.tokens.clone())
                            .err()
                            .map(|e| cx.errors(e));
                        if let Some(e) = e {
                            return Err(e);
                        }
                    }
                    return Err(cx.one(
                        format!(
                            "no `lagrangian!` invocation named `{n}` (the file defines: {})",
                            names(&found)
                        ),
                        found[0].ident,
                    ));
                }
            },
            None if found.len() > 1 => {
                return Err(cx.one(
                    format!(
                        "the file defines {} models ({}): name the one to load",
                        found.len(),
                        names(&found)
                    ),
                    found[1].ident,
                ))
            }
            None => &found[0],
        };
        cx.call_site = span_position(&cx, chosen.start, chosen.end);
        chosen.tokens.clone()
    };
    let def: LagrangianDef = syn::parse2(tokens).map_err(|e| cx.errors(e))?;
    if let Some(n) = name {
        if def.name != n {
            return Err(cx.one(
                format!("the file defines the model `{}`, not `{n}`", def.name),
                def.name.span(),
            ));
        }
    }
    Ok((def, cx))
}

/// The start of `start` to the end of `end`.
fn span_position(cx: &Context, start: Span, end: Span) -> ((usize, usize), (usize, usize)) {
    (cx.position(start).0, cx.position(end).1)
}

fn names(found: &[Invocation]) -> String {
    found
        .iter()
        .map(|i| i.name.as_deref().unwrap_or("?"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The parsed definition of the model in `text` (the file `path`; `name` chooses among the
/// invocations of a Rust file and must match a bare definition's name).
pub fn definition(
    path: &str,
    text: &str,
    name: Option<&str>,
) -> Result<LagrangianDef, Diagnostics> {
    parse(path, text, name).map(|(def, _)| def)
}

/// The model in `text` checked and derived, exactly as [`super::build`] does for the macro:
/// everything the emitter or the run-time tapes ([`super::runtime::tapes`]) need. Every error
/// is a diagnostic located in the file; none panics.
pub fn load(path: &str, text: &str, name: Option<&str>) -> Result<Built, Diagnostics> {
    let (def, cx) = parse(path, text, name)?;
    super::build(def).map_err(|e| cx.errors(e))
}

/// The Rust the macro generates for the model, pretty-printed (the text of the
/// `*_generated_rust.snap` snapshots).
pub fn emit_rust(built: &mut Built) -> String {
    let tokens = super::emit::emit(built);
    match syn::parse2::<syn::File>(tokens.clone()) {
        Ok(file) => prettyplease::unparse(&file),
        // the emitter writes items only; were it ever not to, the tokens are still the code
        Err(_) => tokens.to_string(),
    }
}
