//! Compilation of a folded tree to a tape: SSA with common sub-expressions shared, linear
//! parts kept symbolic and fused, then registers allocated by last use.

use std::collections::HashMap;

use super::{Inst, Op, Out, Src, Tape};
use crate::parse::{Bin, Node, Un};

/// A value during compilation, kept symbolic while it is linear so that chains of `+ − ·c /c`
/// become one instruction. Ids: `0` is `x`, `1` is `y`, `k + 2` the result of instruction `k`.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Val {
    /// A constant.
    C(f64),
    /// `m v + c`.
    Aff { v: u32, m: f64, c: f64 },
    /// `m1 v1 + m2 v2 + c`, `v1 ≠ v2`.
    Lin {
        v1: u32,
        m1: f64,
        v2: u32,
        m2: f64,
        c: f64,
    },
}

type Key = (Op, u32, u32, [u64; 3]);

#[derive(Default)]
struct Builder {
    ssa: Vec<Key>,
    seen: HashMap<Key, u32>,
}

/// Integer exponents up to this size become [`Op::PowI`].
const MAX_POWI: f64 = 64.0;

impl Builder {
    fn push(&mut self, op: Op, a: u32, b: u32, k: [f64; 3]) -> u32 {
        // Commutative operations share one key whatever the operand order.
        let (a, b) = match op {
            Op::Bin(Bin::Mul | Bin::Hypot) if b < a => (b, a),
            _ => (a, b),
        };
        let key = (op, a, b, k.map(f64::to_bits));
        if let Some(&id) = self.seen.get(&key) {
            return id;
        }
        let id = self.ssa.len() as u32 + 2;
        self.ssa.push(key);
        self.seen.insert(key, id);
        id
    }

    /// An id holding `v`, emitting an instruction if `v` is not already a plain value.
    fn id(&mut self, v: Val) -> u32 {
        match v {
            Val::C(c) => self.push(Op::Const, 0, 0, [c, 0.0, 0.0]),
            Val::Aff { v, m, c } if m == 1.0 && c == 0.0 => v,
            Val::Aff { v, m, c } => self.push(Op::Aff, v, 0, [m, 0.0, c]),
            Val::Lin { v1, m1, v2, m2, c } => {
                // Canonical order, for sharing.
                let (v1, m1, v2, m2) = if v2 < v1 {
                    (v2, m2, v1, m1)
                } else {
                    (v1, m1, v2, m2)
                };
                self.push(Op::Lin2, v1, v2, [m1, m2, c])
            }
        }
    }

    /// `v` as `m a + c` (materialising a two-term combination).
    fn affine(&mut self, v: Val) -> (u32, f64, f64) {
        match v {
            Val::Aff { v, m, c } => (v, m, c),
            v => (self.id(v), 1.0, 0.0),
        }
    }

    fn plain(id: u32) -> Val {
        Val::Aff {
            v: id,
            m: 1.0,
            c: 0.0,
        }
    }

    fn scale(v: Val, s: f64) -> Val {
        match v {
            Val::C(c) => Val::C(c * s),
            Val::Aff { v, m, c } => Val::Aff {
                v,
                m: m * s,
                c: c * s,
            },
            Val::Lin { v1, m1, v2, m2, c } => Val::Lin {
                v1,
                m1: m1 * s,
                v2,
                m2: m2 * s,
                c: c * s,
            },
        }
    }

    fn add(&mut self, u: Val, v: Val) -> Val {
        match (u, v) {
            (Val::C(a), Val::C(b)) => Val::C(a + b),
            (Val::C(k), Val::Aff { v, m, c }) | (Val::Aff { v, m, c }, Val::C(k)) => {
                Val::Aff { v, m, c: c + k }
            }
            (Val::C(k), Val::Lin { v1, m1, v2, m2, c })
            | (Val::Lin { v1, m1, v2, m2, c }, Val::C(k)) => Val::Lin {
                v1,
                m1,
                v2,
                m2,
                c: c + k,
            },
            (
                Val::Aff {
                    v: v1,
                    m: m1,
                    c: c1,
                },
                Val::Aff {
                    v: v2,
                    m: m2,
                    c: c2,
                },
            ) => {
                if v1 == v2 {
                    Val::Aff {
                        v: v1,
                        m: m1 + m2,
                        c: c1 + c2,
                    }
                } else {
                    Val::Lin {
                        v1,
                        m1,
                        v2,
                        m2,
                        c: c1 + c2,
                    }
                }
            }
            (Val::Lin { .. }, _) => {
                let (a, m, c) = self.affine(u);
                self.add(Val::Aff { v: a, m, c }, v)
            }
            (_, Val::Lin { .. }) => {
                let (b, m, c) = self.affine(v);
                self.add(u, Val::Aff { v: b, m, c })
            }
        }
    }

    /// `f(v)` for a one-argument function, the affine part of `v` fused in.
    fn unary(&mut self, op: Op, v: Val, k2: f64) -> Val {
        let (a, m, c) = self.affine(v);
        Self::plain(self.push(op, a, 0, [m, c, k2]))
    }

    fn emit(&mut self, n: &Node) -> Val {
        match n {
            Node::Const(c) => Val::C(*c),
            Node::X => Self::plain(0),
            Node::Y => Self::plain(1),
            Node::Un(f, a) => match (f, self.emit(a)) {
                (f, Val::C(c)) => Val::C(f.apply(c)),
                (Un::Neg, v) => Self::scale(v, -1.0),
                (f, v) => self.unary(Op::Un(*f), v, 0.0),
            },
            Node::Bin(f, a, b) => {
                let (a, b) = (self.emit(a), self.emit(b));
                self.binary(*f, a, b)
            }
        }
    }

    fn binary(&mut self, f: Bin, a: Val, b: Val) -> Val {
        use Val::C;
        match (f, a, b) {
            (_, C(a), C(b)) => C(f.apply(a, b)),
            (Bin::Add, a, b) => self.add(a, b),
            (Bin::Sub, a, b) => self.add(a, Self::scale(b, -1.0)),
            (Bin::Mul, v, C(c)) | (Bin::Mul, C(c), v) => Self::scale(v, c),
            (Bin::Div, v, C(c)) => Self::scale(v, 1.0 / c),
            (Bin::Div, C(c), v) => {
                let r = self.unary(Op::Recip, v, 0.0);
                Self::scale(r, c)
            }
            (Bin::Pow, v, C(c)) => {
                if c == 0.0 {
                    C(1.0)
                } else if c == 1.0 {
                    v
                } else if c == 2.0 {
                    self.unary(Op::Sq, v, 0.0)
                } else if c == 0.5 {
                    self.unary(Op::Un(Un::Sqrt), v, 0.0)
                } else if c == -1.0 {
                    self.unary(Op::Recip, v, 0.0)
                } else if c.fract() == 0.0 && c.abs() <= MAX_POWI {
                    self.unary(Op::PowI, v, c)
                } else {
                    self.unary(Op::PowF, v, c)
                }
            }
            // cʷ = exp(w ln c) for c > 0.
            (Bin::Pow, C(c), v) if c > 0.0 => {
                let t = Self::scale(v, c.ln());
                self.unary(Op::Un(Un::Exp), t, 0.0)
            }
            (f, a, b) => {
                let (a, b) = (self.id(a), self.id(b));
                if f == Bin::Mul && a == b {
                    return Self::plain(self.push(Op::Sq, a, 0, [1.0, 0.0, 0.0]));
                }
                Self::plain(self.push(Op::Bin(f), a, b, [0.0; 3]))
            }
        }
    }
}

impl Tape {
    /// Compiles a folded tree (`None` if it needs more than `u16::MAX` values).
    ///
    /// The tree is emitted in post-order, so an operand is most often the result of the
    /// instruction just before: that one is taken from the accumulator, which stays in CPU
    /// registers, and only values needed later are stored (a round trip through memory costs
    /// more than the arithmetic of a hyper-dual operation).
    pub(crate) fn compile(node: &Node) -> Option<Tape> {
        let mut b = Builder::default();
        let out = b.emit(node);
        let out = b.id(out);
        if b.ssa.len() + 2 > usize::from(u16::MAX) {
            return None;
        }
        let operands = |op: Op, a: u32, bb: u32| -> (Option<u32>, Option<u32>) {
            match op {
                Op::Const => (None, None),
                Op::Bin(_) | Op::Lin2 => (Some(a), Some(bb)),
                _ => (Some(a), None),
            }
        };
        let n = b.ssa.len() + 2;
        let id_of = |k: usize| (k + 2) as u32;
        // Whether each value is read from memory, and its last such read.
        let mut stored = vec![false; n];
        let mut last = vec![0usize; n];
        for (k, &(op, a, bb, _)) in b.ssa.iter().enumerate() {
            let (oa, ob) = operands(op, a, bb);
            for o in [oa, ob].into_iter().flatten() {
                // x, y are rebuilt, the previous result is in the accumulator.
                if o >= 2 && (k == 0 || o != id_of(k - 1)) {
                    stored[o as usize] = true;
                    last[o as usize] = k;
                }
            }
        }
        // The output is normally the root, emitted last, so it is in the accumulator.
        let out_in_acc = out >= 2 && out == id_of(b.ssa.len().wrapping_sub(1));
        if out >= 2 && !out_in_acc {
            stored[out as usize] = true;
            last[out as usize] = usize::MAX;
        }
        let mut reg = vec![0u16; n];
        let mut free: Vec<u16> = Vec::new();
        let mut regs = 0usize;
        let mut insts = Vec::with_capacity(b.ssa.len());
        for (k, &(op, a, bb, kb)) in b.ssa.iter().enumerate() {
            let src = |o: u32| match o {
                0 => Src::X,
                1 => Src::Y,
                o if k > 0 && o == id_of(k - 1) => Src::Acc,
                _ => Src::Reg,
            };
            let (oa, ob) = operands(op, a, bb);
            let (src_a, src_b) = (oa.map_or(Src::X, src), ob.map_or(Src::X, src));
            let (ra, rb) = (reg[a as usize], reg[bb as usize]);
            // Free the registers read for the last time here (before allocating the
            // destination: operands are read before the result is written).
            let mut read = [oa, ob];
            if oa == ob {
                read[1] = None;
            }
            for o in read.into_iter().flatten() {
                if src(o) == Src::Reg && last[o as usize] == k {
                    free.push(reg[o as usize]);
                }
            }
            let id = id_of(k) as usize;
            let store = stored[id];
            let dst = if store {
                free.pop().unwrap_or_else(|| {
                    regs += 1;
                    (regs - 1) as u16
                })
            } else {
                0
            };
            reg[id] = dst;
            insts.push(Inst {
                op,
                src_a,
                src_b,
                store,
                affine: kb[0] != 1f64.to_bits() || kb[1] != 0f64.to_bits(),
                dst,
                a: ra,
                b: rb,
                k: kb.map(f64::from_bits),
            });
        }
        let out = match out {
            0 => Out::X,
            1 => Out::Y,
            _ if out_in_acc => Out::Acc,
            o => Out::Reg(reg[o as usize]),
        };
        Some(Tape { insts, regs, out })
    }
}
