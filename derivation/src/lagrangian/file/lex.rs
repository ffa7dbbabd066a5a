//! The tokens of a model file, with a rustc-like message where the text is not Rust tokens
//! (the lexer only says where it stopped; what stopped it is read from the text there).

use std::str::FromStr;

use proc_macro2::{LexError, TokenStream};

/// Above this size a file is refused before lexing: the token spans address the text with
/// 32-bit offsets, and no model comes near it (the 24-DOF spine's file is 29 KB).
pub(super) const MAX_FILE_BYTES: usize = 1 << 26;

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
