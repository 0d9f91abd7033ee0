//! Lexer and recursive-descent parser: formula text → an [`Node`] tree with every name resolved
//! (parameters and constants are substituted, constant sub-trees folded).
//!
//! Grammar, loosest first (`^` is right-associative and binds tighter than unary minus, so
//! `-x^2 = -(x^2)` and `2^-x` is allowed):
//!
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '/') unary)*
//! unary   := ('-' | '+') unary | power
//! power   := primary ('^' unary)?
//! primary := number | name | name '(' expr (',' expr)* ')' | '(' expr ')'
//! ```

use std::collections::BTreeMap;

use crate::ExprError;
use crate::error::{short_number, shown};

/// A one-argument smooth function (or negation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Un {
    Neg,
    Sqrt,
    Exp,
    Ln,
    Sin,
    Cos,
    Tan,
    Sinh,
    Cosh,
    Tanh,
    Asin,
    Acos,
    Atan,
}

impl Un {
    pub(crate) fn apply(self, a: f64) -> f64 {
        match self {
            Self::Neg => -a,
            Self::Sqrt => a.sqrt(),
            Self::Exp => a.exp(),
            Self::Ln => a.ln(),
            Self::Sin => a.sin(),
            Self::Cos => a.cos(),
            Self::Tan => a.tan(),
            Self::Sinh => a.sinh(),
            Self::Cosh => a.cosh(),
            Self::Tanh => a.tanh(),
            Self::Asin => a.asin(),
            Self::Acos => a.acos(),
            Self::Atan => a.atan(),
        }
    }
}

/// A two-argument operator or function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Bin {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Atan2,
    Hypot,
}

impl Bin {
    pub(crate) fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            Self::Add => a + b,
            Self::Sub => a - b,
            Self::Mul => a * b,
            Self::Div => a / b,
            Self::Pow => a.powf(b),
            Self::Atan2 => a.atan2(b),
            Self::Hypot => a.hypot(b),
        }
    }
}

/// The parsed formula. Parameters and constants are already numbers; a sub-tree whose leaves
/// are all numbers is folded into one [`Node::Const`].
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Node {
    Const(f64),
    X,
    Y,
    Un(Un, Box<Node>),
    Bin(Bin, Box<Node>, Box<Node>),
}

impl Node {
    /// The total degree in `(x, y)` when the formula is a polynomial, else `None`.
    pub(crate) fn degree(&self) -> Option<u32> {
        match self {
            Node::Const(_) => Some(0),
            Node::X | Node::Y => Some(1),
            Node::Un(Un::Neg, a) => a.degree(),
            Node::Bin(Bin::Add | Bin::Sub, a, b) => Some(a.degree()?.max(b.degree()?)),
            Node::Bin(Bin::Mul, a, b) => a.degree()?.checked_add(b.degree()?),
            Node::Bin(Bin::Div, a, b) => match **b {
                Node::Const(c) if c != 0.0 => a.degree(),
                _ => None,
            },
            Node::Bin(Bin::Pow, a, b) => match **b {
                Node::Const(c) if c >= 0.0 && c.fract() == 0.0 && c <= 16.0 => {
                    a.degree()?.checked_mul(c as u32)
                }
                _ => None,
            },
            Node::Un(..) | Node::Bin(..) => None,
        }
    }

    fn un(f: Un, a: Node) -> Node {
        match a {
            Node::Const(c) => Node::Const(f.apply(c)),
            a => Node::Un(f, Box::new(a)),
        }
    }
    fn bin(f: Bin, a: Node, b: Node) -> Node {
        match (a, b) {
            (Node::Const(a), Node::Const(b)) => Node::Const(f.apply(a, b)),
            (a, b) => Node::Bin(f, Box::new(a), Box::new(b)),
        }
    }
}

/// The names a parameter may not take.
pub(crate) const RESERVED: &[&str] = &[
    "x", "y", "pi", "e", "sin", "cos", "tan", "exp", "ln", "sqrt", "atan2", "hypot", "pow", "sinh",
    "cosh", "tanh", "asin", "acos", "atan",
];

fn function(name: &str) -> Option<(usize, Fun)> {
    let u = |f| Some((1, Fun::Un(f)));
    let b = |f| Some((2, Fun::Bin(f)));
    match name {
        "sqrt" => u(Un::Sqrt),
        "exp" => u(Un::Exp),
        "ln" => u(Un::Ln),
        "sin" => u(Un::Sin),
        "cos" => u(Un::Cos),
        "tan" => u(Un::Tan),
        "sinh" => u(Un::Sinh),
        "cosh" => u(Un::Cosh),
        "tanh" => u(Un::Tanh),
        "asin" => u(Un::Asin),
        "acos" => u(Un::Acos),
        "atan" => u(Un::Atan),
        "atan2" => b(Bin::Atan2),
        "hypot" => b(Bin::Hypot),
        "pow" => b(Bin::Pow),
        _ => None,
    }
}

#[derive(Clone, Copy)]
enum Fun {
    Un(Un),
    Bin(Bin),
}

pub(crate) fn is_identifier(s: &str) -> bool {
    let mut c = s.chars();
    c.next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && c.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(f64),
    Name(String),
    Op(char),
    End,
}

/// The longest formula accepted, in tokens. It bounds the depth of the tree, and so the
/// recursion of the parser and the compiler.
pub(crate) const MAX_TOKENS: usize = 4096;

/// The longest formula accepted, in bytes of UTF-8, checked before anything else so that the
/// text a parse holds (one `char` per byte at most, the tokens, the names) stays under about
/// 0.5 MB whatever the input.
pub(crate) const MAX_BYTES: usize = 65_536;

/// The deepest nesting accepted (parentheses, function arguments, exponents, unary signs).
pub(crate) const MAX_DEPTH: usize = 128;

/// Splits `src` into tokens, each with its 1-based character column. Refuses a text longer than
/// [`MAX_BYTES`] before reading it and stops at the first token past [`MAX_TOKENS`].
fn lex(src: &str) -> Result<Vec<(Tok, usize)>, ExprError> {
    if src.len() > MAX_BYTES {
        return Err(ExprError::Syntax {
            column: src
                .char_indices()
                .take_while(|&(i, _)| i < MAX_BYTES)
                .count()
                + 1,
            message: format!(
                "formula too long ({} bytes; at most {MAX_BYTES})",
                src.len()
            ),
        });
    }
    let chars: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let col = i + 1;
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        if out.len() == MAX_TOKENS {
            return Err(ExprError::Syntax {
                column: col,
                message: format!("formula too long (more than {MAX_TOKENS} tokens)"),
            });
        }
        if c.is_ascii_digit() || c == '.' {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            if i < chars.len() && chars[i] == '.' {
                i += 1;
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
            }
            // An exponent only if digits follow (`2e` is `2` then the name `e`, a syntax error).
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    while j < chars.len() && chars[j].is_ascii_digit() {
                        j += 1;
                    }
                    i = j;
                }
            }
            let text: String = chars[start..i].iter().collect();
            let v = text.parse::<f64>().map_err(|_| ExprError::Syntax {
                column: col,
                message: format!("malformed number `{}`", shown(&text)),
            })?;
            out.push((Tok::Num(v), col));
        } else if c.is_ascii_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_ascii_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push((Tok::Name(chars[start..i].iter().collect()), col));
        } else if "+-*/^(),".contains(c) {
            out.push((Tok::Op(c), col));
            i += 1;
        } else {
            return Err(ExprError::Syntax {
                column: col,
                message: format!("unexpected character `{}`", c.escape_debug()),
            });
        }
    }
    out.push((Tok::End, chars.len() + 1));
    Ok(out)
}

struct Parser<'a> {
    toks: Vec<(Tok, usize)>,
    pos: usize,
    depth: usize,
    params: &'a BTreeMap<String, f64>,
    /// A curve's coordinate `x(w)` or `y(w)`: the one variable is `w` (held in the `x` slot of
    /// the hyper-dual numbers), and `x`, `y` are not names.
    curve: bool,
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Num(v) => format!("number `{}`", short_number(*v)),
        Tok::Name(n) => format!("name `{}`", shown(n)),
        Tok::Op(c) => format!("`{c}`"),
        Tok::End => "end of formula".to_owned(),
    }
}

impl Parser<'_> {
    fn peek(&self) -> &Tok {
        &self.toks[self.pos].0
    }
    fn col(&self) -> usize {
        self.toks[self.pos].1
    }
    fn eat(&mut self, c: char) -> bool {
        if *self.peek() == Tok::Op(c) {
            self.pos += 1;
            true
        } else {
            false
        }
    }
    fn error(&self, expected: &str) -> ExprError {
        ExprError::Syntax {
            column: self.col(),
            message: format!("expected {expected}, found {}", describe(self.peek())),
        }
    }

    fn expr(&mut self) -> Result<Node, ExprError> {
        let mut a = self.term()?;
        loop {
            if self.eat('+') {
                a = Node::bin(Bin::Add, a, self.term()?);
            } else if self.eat('-') {
                a = Node::bin(Bin::Sub, a, self.term()?);
            } else {
                return Ok(a);
            }
        }
    }
    fn term(&mut self) -> Result<Node, ExprError> {
        let mut a = self.unary()?;
        loop {
            if self.eat('*') {
                a = Node::bin(Bin::Mul, a, self.unary()?);
            } else if self.eat('/') {
                a = Node::bin(Bin::Div, a, self.unary()?);
            } else {
                return Ok(a);
            }
        }
    }
    fn unary(&mut self) -> Result<Node, ExprError> {
        // Every nesting (parentheses, arguments, exponents, signs) passes here.
        if self.depth >= MAX_DEPTH {
            return Err(ExprError::Syntax {
                column: self.col(),
                message: format!("formula nested too deeply (more than {MAX_DEPTH} levels)"),
            });
        }
        self.depth += 1;
        let r = self.unary_inner();
        self.depth -= 1;
        r
    }
    fn unary_inner(&mut self) -> Result<Node, ExprError> {
        if self.eat('-') {
            Ok(Node::un(Un::Neg, self.unary()?))
        } else if self.eat('+') {
            self.unary()
        } else {
            self.power()
        }
    }
    fn power(&mut self) -> Result<Node, ExprError> {
        let base = self.primary()?;
        if self.eat('^') {
            Ok(Node::bin(Bin::Pow, base, self.unary()?))
        } else {
            Ok(base)
        }
    }
    fn primary(&mut self) -> Result<Node, ExprError> {
        let col = self.col();
        match self.peek().clone() {
            Tok::Num(v) => {
                self.pos += 1;
                Ok(Node::Const(v))
            }
            Tok::Op('(') => {
                self.pos += 1;
                let a = self.expr()?;
                if !self.eat(')') {
                    return Err(self.error("`)`"));
                }
                Ok(a)
            }
            Tok::Name(name) => {
                self.pos += 1;
                if *self.peek() == Tok::Op('(') {
                    return self.call(&name, col);
                }
                if let Some(&v) = self.params.get(&name) {
                    return Ok(Node::Const(v));
                }
                match name.as_str() {
                    "w" if self.curve => Ok(Node::X),
                    "x" if !self.curve => Ok(Node::X),
                    "y" if !self.curve => Ok(Node::Y),
                    "pi" => Ok(Node::Const(std::f64::consts::PI)),
                    "e" => Ok(Node::Const(std::f64::consts::E)),
                    _ if function(&name).is_some() => {
                        Err(self.error(&format!("`(` after the function `{name}`")))
                    }
                    _ => Err(ExprError::UnknownName { name, column: col }),
                }
            }
            _ => Err(self.error("a number, a name or `(`")),
        }
    }
    fn call(&mut self, name: &str, col: usize) -> Result<Node, ExprError> {
        let Some((arity, fun)) = function(name) else {
            return Err(ExprError::UnknownName {
                name: name.to_owned(),
                column: col,
            });
        };
        self.pos += 1; // `(`
        let mut args = vec![self.expr()?];
        while self.eat(',') {
            args.push(self.expr()?);
        }
        if !self.eat(')') {
            return Err(self.error("`,` or `)`"));
        }
        if args.len() != arity {
            return Err(ExprError::Arity {
                function: name.to_owned(),
                expected: arity,
                found: args.len(),
                column: col,
            });
        }
        let mut args = args.into_iter();
        let a = args.next().expect("arity checked");
        Ok(match fun {
            Fun::Un(f) => Node::un(f, a),
            Fun::Bin(f) => Node::bin(f, a, args.next().expect("arity checked")),
        })
    }
}

/// Parses `src` with `params` substituted.
pub(crate) fn parse(src: &str, params: &BTreeMap<String, f64>) -> Result<Node, ExprError> {
    parse_in(src, params, false)
}

/// Parses one coordinate of a curve, a formula in `w`, with `params` substituted.
pub(crate) fn parse_curve(src: &str, params: &BTreeMap<String, f64>) -> Result<Node, ExprError> {
    parse_in(src, params, true)
}

fn parse_in(src: &str, params: &BTreeMap<String, f64>, curve: bool) -> Result<Node, ExprError> {
    let mut p = Parser {
        toks: lex(src)?,
        pos: 0,
        depth: 0,
        params,
        curve,
    };
    let node = p.expr()?;
    if *p.peek() != Tok::End {
        return Err(p.error("an operator or the end of the formula"));
    }
    Ok(node)
}
