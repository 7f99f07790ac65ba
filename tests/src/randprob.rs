//! Random CES programs over small probint distributions, each with the output an exhaustive
//! enumeration of the paper's semantics predicts. Statements read variables more than once (so
//! they are implicit probloops), explicit probloops assign their outputs in only some branches
//! (eq. 16's normalisation), and `if`s with probabilistic conditions are lifted. Probabilities
//! are dyadic, so every printed probability is exact in binary and the expected text is exact.

use std::collections::BTreeMap;
use std::fmt::Write;

/// A distribution: value to probability, probabilities summing to 1.
type Dist = BTreeMap<i64, f64>;

const VARS: [&str; 3] = ["a", "b", "c"];

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // xorshift64*: deterministic per seed, no dependency.
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len() as u64) as usize]
    }
}

#[derive(Clone)]
enum Expr {
    Var(usize),
    Const(i64),
    Bin(char, Box<Expr>, Box<Expr>),
}

impl Expr {
    fn random(rng: &mut Rng, depth: u32) -> Expr {
        if depth == 0 || rng.below(3) == 0 {
            return if rng.below(4) == 0 {
                Expr::Const(rng.below(5) as i64 - 2)
            } else {
                Expr::Var(rng.below(VARS.len() as u64) as usize)
            };
        }
        let op = *rng.pick(&['+', '-', '*']);
        Expr::Bin(
            op,
            Box::new(Expr::random(rng, depth - 1)),
            Box::new(Expr::random(rng, depth - 1)),
        )
    }

    fn text(&self) -> String {
        match self {
            Expr::Var(v) => VARS[*v].to_string(),
            Expr::Const(c) if *c < 0 => format!("({c})"),
            Expr::Const(c) => c.to_string(),
            Expr::Bin(op, a, b) => format!("({} {op} {})", a.text(), b.text()),
        }
    }

    /// As assigned: reduced `% 7`, so values stay in -6..=6 however statements compose.
    fn assigned_text(&self) -> String {
        format!("{} % 7", self.text())
    }

    fn assigned_value(&self, env: &[i64]) -> i64 {
        self.eval(env) % 7
    }

    fn eval(&self, env: &[i64]) -> i64 {
        match self {
            Expr::Var(v) => env[*v],
            Expr::Const(c) => *c,
            Expr::Bin(op, a, b) => {
                let (a, b) = (a.eval(env), b.eval(env));
                match op {
                    '+' => a + b,
                    '-' => a - b,
                    _ => a * b,
                }
            }
        }
    }

    fn reads(&self, out: &mut Vec<usize>) {
        match self {
            Expr::Var(v) => {
                if !out.contains(v) {
                    out.push(*v)
                }
            }
            Expr::Const(_) => {}
            Expr::Bin(_, a, b) => {
                a.reads(out);
                b.reads(out);
            }
        }
    }
}

/// A condition `lhs < rhs` or `lhs == rhs`.
struct Cond(bool, Expr, Expr);

impl Cond {
    fn random(rng: &mut Rng) -> Cond {
        Cond(
            rng.below(2) == 0,
            Expr::random(rng, 1),
            Expr::random(rng, 1),
        )
    }

    fn text(&self) -> String {
        let op = if self.0 { "<" } else { "==" };
        format!("{} {op} {}", self.1.text(), self.2.text())
    }

    fn holds(&self, env: &[i64]) -> bool {
        let (a, b) = (self.1.eval(env), self.2.eval(env));
        if self.0 {
            a < b
        } else {
            a == b
        }
    }
}

/// Every combination of the listed variables' values, with its probability.
fn combinations(state: &[Dist], vars: &[usize]) -> Vec<(Vec<i64>, f64)> {
    let mut combos = vec![(state.iter().map(|_| 0).collect::<Vec<i64>>(), 1.0)];
    for &v in vars {
        let mut next = Vec::new();
        for (env, p) in &combos {
            for (&value, &q) in &state[v] {
                let mut env = env.clone();
                env[v] = value;
                next.push((env, p * q));
            }
        }
        combos = next;
    }
    combos
}

fn normalised(acc: BTreeMap<i64, f64>) -> Option<Dist> {
    let total: f64 = acc.values().sum();
    (total > 0.0).then(|| acc.into_iter().map(|(v, p)| (v, p / total)).collect())
}

fn random_dist(rng: &mut Rng) -> Dist {
    // Dyadic probabilities: split 1 into 1-3 parts of multiples of 1/8.
    let count = 1 + rng.below(3) as usize;
    let mut parts = vec![1u32; count];
    for _ in count..8 {
        parts[rng.below(count as u64) as usize] += 1;
    }
    let mut dist = Dist::new();
    for part in parts {
        let value = rng.below(7) as i64 - 3;
        *dist.entry(value).or_insert(0.0) += part as f64 / 8.0;
    }
    dist
}

fn list_text(d: &Dist) -> String {
    let items: Vec<String> = d.iter().map(|(v, p)| format!("{{{v}, {p}}}")).collect();
    format!("{{{}}}", items.join(", "))
}

/// A program and the exact stdout the paper's semantics give it.
pub struct Program {
    pub source: String,
    pub expected: String,
}

/// Prints P(var == v) for a range that covers every value the program can produce.
fn print_stmt(var: usize, src: &mut String) {
    let _ = writeln!(
        src,
        "    for (v = -6; v <= 6; v++) if (prob({} == v) > 0.0) printf(\"%d:%.6f \", v, prob({} == v));\n    printf(\"\\n\");",
        VARS[var], VARS[var]
    );
}

fn print_expected(d: &Dist, out: &mut String) {
    for (v, p) in d {
        if *p > 0.0 {
            let _ = write!(out, "{v}:{p:.6} ");
        }
    }
    out.push('\n');
}

/// The program for `seed`: a few statements, each followed by a print of what it assigned.
pub fn generate(seed: u64) -> Program {
    let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    let mut state: Vec<Dist> = VARS.iter().map(|_| random_dist(&mut rng)).collect();
    let mut src = String::from("int main() {\n    int v;\n");
    for (name, d) in VARS.iter().zip(&state) {
        let _ = writeln!(src, "    probint {name} = {};", list_text(d));
    }
    let mut expected = String::new();
    for _ in 0..4 {
        let target = rng.below(VARS.len() as u64) as usize;
        match rng.below(3) {
            0 => {
                // An assignment: one implicit probloop over what it reads.
                let e = Expr::random(&mut rng, 2);
                let mut reads = Vec::new();
                e.reads(&mut reads);
                let mut acc = BTreeMap::new();
                for (env, p) in combinations(&state, &reads) {
                    *acc.entry(e.assigned_value(&env)).or_insert(0.0) += p;
                }
                state[target] = normalised(acc).expect("total 1");
                let _ = writeln!(src, "    {} = {};", VARS[target], e.assigned_text());
            }
            1 => {
                // An explicit probloop whose out-variable is assigned in one branch only.
                let c = Cond::random(&mut rng);
                let e = Expr::random(&mut rng, 2);
                let ins: Vec<usize> = (0..VARS.len()).filter(|&v| v != target).collect();
                let mut acc = BTreeMap::new();
                for (env, p) in combinations(&state, &ins) {
                    if c.holds(&env) {
                        *acc.entry(e.assigned_value(&env)).or_insert(0.0) += p;
                    }
                }
                // No combination assigning the out-variable is a runtime fault: avoid it.
                let Some(d) = normalised(acc) else { continue };
                state[target] = d;
                let list: Vec<&str> = ins.iter().map(|&v| VARS[v]).collect();
                let _ = writeln!(
                    src,
                    "    probloop({}; {}) {{\n        if ({}) {} = {};\n    }}",
                    list.join(", "),
                    VARS[target],
                    c.text(),
                    VARS[target],
                    e.assigned_text()
                );
            }
            _ => {
                // A lifted if: the target keeps its value where the condition is false.
                let c = Cond::random(&mut rng);
                let e = Expr::random(&mut rng, 1);
                let mut reads = Vec::new();
                c.1.reads(&mut reads);
                c.2.reads(&mut reads);
                e.reads(&mut reads);
                if !reads.contains(&target) {
                    reads.push(target);
                }
                let mut acc = BTreeMap::new();
                for (env, p) in combinations(&state, &reads) {
                    let value = if c.holds(&env) {
                        e.assigned_value(&env)
                    } else {
                        env[target]
                    };
                    *acc.entry(value).or_insert(0.0) += p;
                }
                let cond_reads_dist = {
                    let mut r = Vec::new();
                    c.1.reads(&mut r);
                    c.2.reads(&mut r);
                    !r.is_empty()
                };
                if !cond_reads_dist {
                    continue;
                }
                state[target] = normalised(acc).expect("total 1");
                let _ = writeln!(
                    src,
                    "    if ({}) {} = {};",
                    c.text(),
                    VARS[target],
                    e.assigned_text()
                );
            }
        }
        print_stmt(target, &mut src);
        print_expected(&state[target], &mut expected);
    }
    src.push_str("    return 0;\n}\n");
    Program {
        source: src,
        expected,
    }
}
