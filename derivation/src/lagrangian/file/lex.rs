//! The tokens of a model file, with a rustc-like message where the text is not Rust tokens
//! (the lexer only says where it stopped; what stopped it is read from the text there).

use std::str::FromStr;

use proc_macro2::{LexError, Span, TokenStream, TokenTree};

/// Above this size a file is refused before lexing: the token spans address the text with
/// 32-bit offsets, and no model comes near it (the 24-DOF spine's file is 29 KB).
pub(super) const MAX_FILE_BYTES: usize = 1 << 26;

/// The deepest nesting of delimiters, and the longest chain of `^` and prefix signs, a model
/// file may hold. The expression parser and the symbolic core recurse on both, so a file
/// beyond them could exhaust the stack (an abort, not an error); no model comes near (the
/// catalog's deepest is 6 levels).
pub(super) const MAX_NESTING: usize = 64;

/// A lexing failure: the message and the byte offset it points at.
pub(super) struct Failure {
    pub message: String,
    pub offset: usize,
}

/// The tokens of `text` (a leading byte order mark skipped, as rustc skips it).
pub(super) fn tokens(text: &str) -> Result<TokenStream, Failure> {
    TokenStream::from_str(text).map_err(|e| failure(text, &e))
}

/// A character as rustc quotes it in "unknown start of token".
fn quoted(c: char) -> String {
    if c.is_ascii_graphic() {
        c.to_string()
    } else {
        c.escape_unicode().to_string()
    }
}

fn failure(text: &str, e: &LexError) -> Failure {
    let offset = e.span().byte_range().start.min(text.len());
    let rest = text.get(offset..).unwrap_or("");
    let message = match rest.chars().next() {
        None => "unexpected end of file".to_string(),
        Some(c @ ('(' | '[' | '{')) => {
            let close = match c {
                '(' => ')',
                '[' => ']',
                _ => '}',
            };
            format!("this file contains an unclosed delimiter: `{c}` has no matching `{close}`")
        }
        Some(c @ (')' | ']' | '}')) => {
            if unopened(&text[..offset]) {
                format!("unexpected closing delimiter: `{c}`")
            } else {
                format!("mismatched closing delimiter: `{c}`")
            }
        }
        Some(_) if rest.starts_with("/*") => "unterminated block comment".to_string(),
        Some(_) if rest.starts_with('"') || rest.starts_with("b\"") || rest.starts_with("c\"") => {
            "unterminated double quote string".to_string()
        }
        Some(_) if rest.starts_with('r') || rest.starts_with("br") => {
            "unterminated raw string".to_string()
        }
        Some('\'') => "unterminated character literal".to_string(),
        Some(c) => format!("unknown start of token: {}", quoted(c)),
    };
    Failure { message, offset }
}

/// Whether a closing delimiter after `before` closes nothing (rather than the wrong opener):
/// whether every delimiter opened in `before` is closed. Delimiters in comments and literals
/// are not told apart: the lexer accepted everything up to here, so a rough count only
/// chooses between two messages.
fn unopened(before: &str) -> bool {
    let depth: i64 = before
        .chars()
        .map(|c| match c {
            '(' | '[' | '{' => 1,
            ')' | ']' | '}' => -1,
            _ => 0,
        })
        .sum();
    depth <= 0
}

/// The first place where `tokens` nest deeper than [`MAX_NESTING`] delimiters, or chain more
/// than [`MAX_NESTING`] powers and prefix signs (`a ^ b ^ c`, `- - a`), with what is wrong.
/// Iterative: it must not recurse on what it guards against.
pub(super) fn too_deep(tokens: &TokenStream) -> Option<(String, Span)> {
    // one entry per open group: its remaining tokens and the chain length so far in it
    let mut stack: Vec<(
        proc_macro2::token_stream::IntoIter,
        usize,
        Option<TokenTree>,
    )> = vec![(tokens.clone().into_iter(), 0, None)];
    while let Some((iter, chain, previous)) = stack.last_mut() {
        let Some(tree) = iter.next() else {
            stack.pop();
            continue;
        };
        let operator_before = match previous {
            None => true,
            Some(TokenTree::Punct(p)) => !matches!(p.as_char(), ')' | ']' | '}'),
            Some(_) => false,
        };
        match &tree {
            TokenTree::Punct(p) => match p.as_char() {
                '^' => *chain += 1,
                '-' | '+' if operator_before => *chain += 1,
                '-' | '+' | '*' | '/' | ',' | ';' | '=' => *chain = 0,
                _ => {}
            },
            TokenTree::Group(_) | TokenTree::Ident(_) | TokenTree::Literal(_) => {}
        }
        if *chain > MAX_NESTING {
            return Some((
                format!(
                    "more than {MAX_NESTING} powers and signs in a chain: split the expression \
                     with `let`"
                ),
                tree.span(),
            ));
        }
        *previous = Some(tree.clone());
        if let TokenTree::Group(g) = tree {
            if stack.len() > MAX_NESTING {
                return Some((
                    format!(
                        "delimiters nested more than {MAX_NESTING} deep: split the expression \
                         with `let`"
                    ),
                    g.span_open(),
                ));
            }
            stack.push((g.stream().into_iter(), 0, None));
        }
    }
    None
}
