//! A whitespace tokenizer over an in-memory text file that tracks line numbers, shared by the
//! OFF reader and the ASCII PLY reader. Working on bytes (not `str`) means a file with stray
//! non-UTF-8 bytes still gets a located "bad token" error instead of failing as a whole.

/// Splits `data` into whitespace-separated tokens. With `hash_comments`, `#` starts a
/// comment that runs to the end of the line (OFF); PLY bodies have no comments.
#[derive(Clone)]
pub(crate) struct Tokens<'a> {
    data: &'a [u8],
    pos: usize,
    line: usize,
    /// Line of the last token returned (where "unexpected end of file" is reported).
    last_line: usize,
    hash_comments: bool,
}

fn is_space(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r' | b'\n' | 0x0b | 0x0c)
}

impl<'a> Tokens<'a> {
    /// `first_line` is the 1-based line number of `data[0]` (PLY bodies start after a header).
    pub fn new(data: &'a [u8], first_line: usize, hash_comments: bool) -> Self {
        Tokens {
            data,
            pos: 0,
            line: first_line,
            last_line: first_line,
            hash_comments,
        }
    }

    /// Skips whitespace and comments; with `stop_at_newline` it stops before a line break.
    fn skip(&mut self, stop_at_newline: bool) {
        while let Some(&b) = self.data.get(self.pos) {
            if b == b'\n' {
                if stop_at_newline {
                    return;
                }
                self.line += 1;
                self.pos += 1;
            } else if is_space(b) {
                self.pos += 1;
            } else if b == b'#' && self.hash_comments {
                while self.pos < self.data.len() && self.data[self.pos] != b'\n' {
                    self.pos += 1;
                }
            } else {
                return;
            }
        }
    }

    fn take(&mut self) -> Option<(&'a [u8], usize)> {
        let start = self.pos;
        while let Some(&b) = self.data.get(self.pos) {
            if is_space(b) || (b == b'#' && self.hash_comments) {
                break;
            }
            self.pos += 1;
        }
        if self.pos == start {
            return None;
        }
        self.last_line = self.line;
        Some((&self.data[start..self.pos], self.line))
    }

    /// The next token and the (1-based) line it is on, crossing line breaks.
    pub fn next_token(&mut self) -> Option<(&'a [u8], usize)> {
        self.skip(false);
        self.take()
    }

    /// The next token on the current line only (`None` at a line break or the end).
    pub fn next_on_line(&mut self) -> Option<(&'a [u8], usize)> {
        self.skip(true);
        self.take()
    }

    /// The line of the last token returned: the place to report a premature end of file.
    pub fn last_line(&self) -> usize {
        self.last_line
    }
}

/// A token for an error message: lossy UTF-8 with control characters escaped (`\u{1b}`),
/// shortened so a binary blob can neither flood nor drive the terminal.
pub(crate) fn show(tok: &[u8]) -> String {
    const MAX: usize = 40;
    let s = crate::error::escape_control(&String::from_utf8_lossy(&tok[..tok.len().min(MAX)]));
    if tok.len() > MAX {
        format!("{s}...")
    } else {
        s
    }
}

pub(crate) fn parse_f64(tok: &[u8]) -> Option<f64> {
    std::str::from_utf8(tok).ok()?.parse().ok()
}

pub(crate) fn parse_i64(tok: &[u8]) -> Option<i64> {
    std::str::from_utf8(tok).ok()?.parse().ok()
}
