//! The editor grammar (docs/editors/ces.tmLanguage.json) against the sample programs.
//!
//! The grammar must be well-formed: known keys only, scopes ending in `.ces`, resolvable
//! includes, and every pattern compiling with the `regex` crate (so it stays in the subset that
//! Oniguruma, which VS Code uses, and Rust agree on). Then every `.ces` file under `programs/`
//! is tokenised with it by a small TextMate-style scanner (line by line; at each position the
//! earliest match of the top-level rules wins, the first rule on a tie; a `begin`/`end` rule
//! opens a region, which may span lines, and inside it only its `end` and its own `match`
//! patterns apply), and compared with an independent hand-written scan of the same file: every
//! comment and string must be scoped as one throughout, and every keyword, builtin, constant,
//! directive, number and CES operator in code must get its intended scope.

use regex::Regex;
use serde_json::{Map, Value};
use std::path::{Path, PathBuf};

const GRAMMAR: &str = include_str!("../../docs/editors/ces.tmLanguage.json");

// ---- the grammar, compiled ----

struct Captures(Vec<(usize, String)>);

enum Rule {
    Match {
        regex: Regex,
        name: Option<String>,
        captures: Captures,
    },
    Region(Region),
}

struct Region {
    begin: Regex,
    end: Regex,
    name: Option<String>,
    begin_captures: Captures,
    end_captures: Captures,
    /// Only `match` rules: the scanner opens no region inside a region.
    patterns: Vec<Rule>,
}

struct Grammar {
    rules: Vec<Rule>,
}

const RULE_KEYS: [&str; 11] = [
    "name",
    "contentName",
    "match",
    "begin",
    "end",
    "captures",
    "beginCaptures",
    "endCaptures",
    "patterns",
    "include",
    "comment",
];

/// Compiles the grammar, or says everything that is wrong with it.
fn compile(grammar: &Value) -> Result<Grammar, Vec<String>> {
    let mut errors = Vec::new();
    let top = grammar.as_object().expect("the grammar is a JSON object");
    if top.get("scopeName").and_then(Value::as_str) != Some("source.ces") {
        errors.push("scopeName must be source.ces".to_string());
    }
    let file_types = top.get("fileTypes").and_then(Value::as_array);
    if !file_types.is_some_and(|t| t.iter().any(|t| t == "ces")) {
        errors.push("fileTypes must list ces".to_string());
    }
    let empty = Map::new();
    let repository = match top.get("repository") {
        None => &empty,
        Some(r) => r.as_object().expect("the repository is an object"),
    };
    // Check every repository entry, even one nothing includes.
    for (key, rule) in repository {
        check_rule(rule, &format!("repository.{key}"), &mut errors);
    }
    let rules = match top.get("patterns").and_then(Value::as_array) {
        Some(list) => {
            for (i, rule) in list.iter().enumerate() {
                check_rule(rule, &format!("patterns[{i}]"), &mut errors);
            }
            flatten(list, repository, 0, &mut errors)
        }
        None => {
            errors.push("no top-level patterns".to_string());
            Vec::new()
        }
    };
    if errors.is_empty() {
        Ok(Grammar { rules })
    } else {
        Err(errors)
    }
}

/// Structural checks of one rule and the rules inside it.
fn check_rule(rule: &Value, at: &str, errors: &mut Vec<String>) {
    let Some(object) = rule.as_object() else {
        errors.push(format!("{at}: a rule must be an object"));
        return;
    };
    for key in object.keys() {
        if !RULE_KEYS.contains(&key.as_str()) {
            errors.push(format!("{at}: unknown key {key:?}"));
        }
    }
    for key in ["name", "contentName"] {
        if let Some(scope) = object.get(key) {
            check_scope(scope, &format!("{at}.{key}"), errors);
        }
    }
    for key in ["match", "begin", "end"] {
        if let Some(pattern) = object.get(key) {
            if let Err(e) = regex(pattern) {
                errors.push(format!("{at}.{key}: {e}"));
            }
        }
    }
    let kinds = ["match", "begin", "include", "patterns"]
        .iter()
        .filter(|k| object.contains_key(**k))
        .count();
    if kinds == 0 {
        errors.push(format!("{at}: neither match, begin, include nor patterns"));
    }
    if object.contains_key("begin") != object.contains_key("end") {
        errors.push(format!("{at}: begin and end go together"));
    }
    if object.contains_key("match") && object.contains_key("begin") {
        errors.push(format!("{at}: both match and begin"));
    }
    for key in ["captures", "beginCaptures", "endCaptures"] {
        if let Some(captures) = object.get(key) {
            match captures.as_object() {
                Some(map) => {
                    for (group, capture) in map {
                        if group.parse::<usize>().is_err() {
                            errors.push(format!("{at}.{key}: group {group:?} is not a number"));
                        }
                        match capture.get("name") {
                            Some(scope) => {
                                check_scope(scope, &format!("{at}.{key}.{group}"), errors)
                            }
                            None => errors.push(format!("{at}.{key}.{group}: no name")),
                        }
                    }
                }
                None => errors.push(format!("{at}.{key}: not an object")),
            }
        }
    }
    if let Some(patterns) = object.get("patterns") {
        match patterns.as_array() {
            Some(list) => {
                for (i, inner) in list.iter().enumerate() {
                    check_rule(inner, &format!("{at}.patterns[{i}]"), errors);
                }
            }
            None => errors.push(format!("{at}.patterns: not an array")),
        }
    }
}

fn check_scope(scope: &Value, at: &str, errors: &mut Vec<String>) {
    match scope.as_str() {
        Some(s) if s.split(' ').all(|part| part.ends_with(".ces")) => {}
        _ => errors.push(format!(
            "{at}: scope {scope} must be a string ending in .ces"
        )),
    }
}

/// A pattern as the `regex` crate compiles it, refusing what only Rust would accept.
fn regex(pattern: &Value) -> Result<Regex, String> {
    let text = pattern.as_str().ok_or("a pattern must be a string")?;
    for rust_only in ["(?P<", "(?<", "(?x", "(?U", "(?R"] {
        if text.contains(rust_only) {
            return Err(format!(
                "{text:?}: {rust_only} is not portable to Oniguruma"
            ));
        }
    }
    Regex::new(text).map_err(|e| format!("{text:?}: {e}"))
}

/// The rules a pattern list stands for, includes resolved (patterns-only entries are spliced).
fn flatten(
    list: &[Value],
    repository: &Map<String, Value>,
    depth: usize,
    errors: &mut Vec<String>,
) -> Vec<Rule> {
    let mut rules = Vec::new();
    if depth > 16 {
        errors.push("includes nest too deep (a cycle?)".to_string());
        return rules;
    }
    for rule in list {
        let Some(object) = rule.as_object() else {
            continue;
        };
        if let Some(include) = object.get("include").and_then(Value::as_str) {
            match include
                .strip_prefix('#')
                .and_then(|key| repository.get(key))
            {
                Some(target) => {
                    rules.extend(flatten(
                        std::slice::from_ref(target),
                        repository,
                        depth + 1,
                        errors,
                    ));
                }
                None => errors.push(format!("include {include:?} names no repository entry")),
            }
            continue;
        }
        let name = object
            .get("name")
            .and_then(Value::as_str)
            .map(str::to_string);
        if let Some(pattern) = object.get("match") {
            if let Ok(regex) = regex(pattern) {
                rules.push(Rule::Match {
                    regex,
                    name,
                    captures: captures(object.get("captures")),
                });
            }
        } else if let (Some(begin), Some(end)) = (object.get("begin"), object.get("end")) {
            let inner = object
                .get("patterns")
                .and_then(Value::as_array)
                .map(|list| flatten(list, repository, depth + 1, errors))
                .unwrap_or_default();
            if inner.iter().any(|r| matches!(r, Rule::Region(_))) {
                errors.push(format!(
                    "{name:?}: a region inside a region (this test's scanner cannot follow it)"
                ));
            }
            if let (Ok(begin), Ok(end)) = (regex(begin), regex(end)) {
                rules.push(Rule::Region(Region {
                    begin,
                    end,
                    name,
                    begin_captures: captures(object.get("beginCaptures")),
                    end_captures: captures(object.get("endCaptures")),
                    patterns: inner,
                }));
            }
        } else if let Some(list) = object.get("patterns").and_then(Value::as_array) {
            rules.extend(flatten(list, repository, depth + 1, errors));
        }
    }
    rules
}

fn captures(value: Option<&Value>) -> Captures {
    let mut list = Vec::new();
    if let Some(map) = value.and_then(Value::as_object) {
        for (group, capture) in map {
            if let (Ok(group), Some(name)) =
                (group.parse(), capture.get("name").and_then(Value::as_str))
            {
                list.push((group, name.to_string()));
            }
        }
    }
    list.sort();
    Captures(list)
}

// ---- the scanner ----

/// The scopes of every byte of `text`, outermost first.
fn tokenise<'g>(grammar: &'g Grammar, text: &str) -> Vec<Vec<&'g str>> {
    let mut scopes: Vec<Vec<&'g str>> = vec![Vec::new(); text.len()];
    let mut open: Option<&'g Region> = None;
    let mut line_start = 0;
    for line in text.split_inclusive('\n') {
        let mut paint = |from: usize, to: usize, scope: &'g str| {
            for s in &mut scopes[line_start + from..line_start + to] {
                s.push(scope);
            }
        };
        let mut pos = 0;
        while pos < line.len() {
            if let Some(region) = open {
                let end = region.end.captures_at(line, pos);
                let inner = earliest(&region.patterns, line, pos);
                let end_first = match (&end, &inner) {
                    (Some(e), Some((_, i))) => {
                        e.get(0).unwrap().start() <= i.get(0).unwrap().start()
                    }
                    (Some(_), None) => true,
                    (None, _) => false,
                };
                pos = if end_first {
                    let caps = end.unwrap();
                    let m = caps.get(0).unwrap();
                    if let Some(name) = &region.name {
                        paint(pos, m.end(), name);
                    }
                    paint_captures(&mut paint, &caps, &region.end_captures);
                    open = None;
                    m.end()
                } else if let Some((rule, caps)) = inner {
                    let m = caps.get(0).unwrap();
                    if let Some(name) = &region.name {
                        paint(pos, m.end(), name);
                    }
                    if let Rule::Match { name, captures, .. } = rule {
                        if let Some(name) = name {
                            paint(m.start(), m.end(), name);
                        }
                        paint_captures(&mut paint, &caps, captures);
                    }
                    step(line, m.start(), m.end())
                } else {
                    if let Some(name) = &region.name {
                        paint(pos, line.len(), name);
                    }
                    line.len()
                };
                continue;
            }
            let Some((rule, caps)) = earliest(&grammar.rules, line, pos) else {
                break;
            };
            let m = caps.get(0).unwrap();
            match rule {
                Rule::Match { name, captures, .. } => {
                    if let Some(name) = name {
                        paint(m.start(), m.end(), name);
                    }
                    paint_captures(&mut paint, &caps, captures);
                    pos = step(line, m.start(), m.end());
                }
                Rule::Region(region) => {
                    if let Some(name) = &region.name {
                        paint(m.start(), m.end(), name);
                    }
                    paint_captures(&mut paint, &caps, &region.begin_captures);
                    open = Some(region);
                    pos = m.end();
                }
            }
        }
        line_start += line.len();
    }
    scopes
}

/// Where the scanner goes on after a match: its end, or one character on after an empty one.
fn step(line: &str, start: usize, end: usize) -> usize {
    if end > start {
        end
    } else {
        start + line[start..].chars().next().map_or(1, char::len_utf8)
    }
}

fn paint_captures<'g>(
    paint: &mut impl FnMut(usize, usize, &'g str),
    caps: &regex::Captures,
    captures: &'g Captures,
) {
    for (group, name) in &captures.0 {
        if let Some(m) = caps.get(*group) {
            paint(m.start(), m.end(), name);
        }
    }
}

/// The rule whose match starts first at or after `pos` (the first such rule on a tie).
fn earliest<'g, 't>(
    rules: &'g [Rule],
    line: &'t str,
    pos: usize,
) -> Option<(&'g Rule, regex::Captures<'t>)> {
    let mut best: Option<(&'g Rule, regex::Captures<'t>)> = None;
    for rule in rules {
        let regex = match rule {
            Rule::Match { regex, .. } => regex,
            Rule::Region(region) => &region.begin,
        };
        if let Some(caps) = regex.captures_at(line, pos) {
            let start = caps.get(0).unwrap().start();
            if best
                .as_ref()
                .is_none_or(|(_, b)| start < b.get(0).unwrap().start())
            {
                best = Some((rule, caps));
            }
        }
    }
    best
}

// ---- the independent scan ----

/// What a stretch of source must be scoped as.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Expect {
    Comment,
    Str,
    Scope(&'static str),
}

#[derive(Debug)]
struct Expectation {
    start: usize,
    end: usize,
    expect: Expect,
}

const PROB_TYPES: [&str; 5] = ["probchar", "probint", "probfloat", "probbool", "compound"];
const PROB_FUNCTIONS: [&str; 11] = [
    "mean",
    "ml",
    "median",
    "variance",
    "prob",
    "probtrunc",
    "inverse",
    "UNIFORM1D",
    "NORMAL1D",
    "UNIFORM3D",
    "probprint",
];
const HAL: [&str; 8] = [
    "GET_SONAR",
    "GET_ODOM",
    "GET_IMAGE",
    "GET_TARGET",
    "SET_VEL",
    "HORN",
    "GET_BUTTON",
    "LOAD_DATA",
];
const FA_CONSTANTS: [&str; 9] = [
    "NEURONET",
    "RADIALBASIS",
    "POLYNOMIAL",
    "LINEAR",
    "FLOAT",
    "PROBFLOAT",
    "PROBINT",
    "PROBCHAR",
    "PROBBOOL",
];
const FA_PARAMETERS: [&str; 6] = [
    "step_size",
    "momentum",
    "params_init_range",
    "min_gradient",
    "max_gradient",
    "learning_flag",
];
const C_CONTROL: [&str; 12] = [
    "if", "else", "for", "while", "do", "switch", "case", "default", "break", "continue", "return",
    "goto",
];
const C_TYPES: [&str; 14] = [
    "void", "char", "short", "int", "long", "float", "double", "signed", "unsigned", "_Bool",
    "struct", "union", "enum", "typedef",
];
const C_MODIFIERS: [&str; 8] = [
    "auto", "const", "extern", "inline", "register", "restrict", "static", "volatile",
];

/// The scope a word in code must get, if it is one the grammar knows.
fn intended(word: &str) -> Option<&'static str> {
    let scope = if PROB_TYPES.contains(&word) {
        "storage.type.probabilistic.ces"
    } else if word == "fa" {
        "storage.type.approximator.ces"
    } else if word == "probloop" {
        "keyword.control.probloop.ces"
    } else if PROB_FUNCTIONS.contains(&word) {
        "support.function.probabilistic.ces"
    } else if word == "faconfigure" || word == "faset" {
        "support.function.learning.ces"
    } else if word == "prob_dist_resolution" {
        "variable.language.resolution.ces"
    } else if HAL.contains(&word) {
        "support.function.hal.ces"
    } else if FA_CONSTANTS.contains(&word) {
        "support.constant.approximator.ces"
    } else if FA_PARAMETERS.contains(&word) {
        "support.constant.fa-parameter.ces"
    } else if C_CONTROL.contains(&word) {
        "keyword.control.ces"
    } else if C_TYPES.contains(&word) {
        "storage.type.ces"
    } else if C_MODIFIERS.contains(&word) {
        "storage.modifier.ces"
    } else if word == "sizeof" {
        "keyword.operator.sizeof.ces"
    } else {
        return None;
    };
    Some(scope)
}

fn is_word_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// Comments, strings and the tokens of interest, found the way a C lexer would.
fn expectations(text: &str) -> Vec<Expectation> {
    let bytes = text.as_bytes();
    let mut found = Vec::new();
    let mut push = |start, end, expect| {
        found.push(Expectation { start, end, expect });
    };
    let mut i = 0;
    let mut line_start = true;
    while i < bytes.len() {
        let b = bytes[i];
        let next = bytes.get(i + 1).copied();
        let start = i;
        if b == b'/' && next == Some(b'*') {
            i = text[i + 2..]
                .find("*/")
                .map_or(bytes.len(), |at| i + 2 + at + 2);
            push(start, i, Expect::Comment);
            // The rest of the line after a comment is not a line start.
            line_start = false;
            continue;
        }
        if b == b'/' && next == Some(b'/') {
            i = text[i..].find('\n').map_or(bytes.len(), |at| i + at);
            push(start, i, Expect::Comment);
            continue;
        }
        if b == b'"' || b == b'\'' {
            i += 1;
            while i < bytes.len() && bytes[i] != b {
                i += if bytes[i] == b'\\' { 2 } else { 1 };
            }
            i = (i + 1).min(bytes.len());
            push(start, i, Expect::Str);
            line_start = false;
            continue;
        }
        if b == b'\n' {
            line_start = true;
            i += 1;
            continue;
        }
        if b == b' ' || b == b'\t' || b == b'\r' {
            i += 1;
            continue;
        }
        if b == b'#' && line_start {
            push(i, i + 1, Expect::Scope("keyword.control.directive.ces"));
            i += 1;
            while i < bytes.len() && (bytes[i] == b' ' || bytes[i] == b'\t') {
                i += 1;
            }
            let word = i;
            while i < bytes.len() && is_word_byte(bytes[i]) {
                i += 1;
            }
            if i > word {
                push(word, i, Expect::Scope("keyword.control.directive.ces"));
            }
            line_start = false;
            continue;
        }
        line_start = false;
        if b == b'#' {
            push(i, i + 1, Expect::Scope("keyword.operator.bayes.ces"));
            i += 1;
        } else if b == b'<' && next == Some(b'-') {
            push(i, i + 2, Expect::Scope("keyword.operator.training.ces"));
            i += 2;
        } else if b == b'<' && next == Some(b'<') {
            i += 2;
        } else if b.is_ascii_digit() || (b == b'.' && next.is_some_and(|n| n.is_ascii_digit())) {
            // A C preprocessing number: digits, letters, dots, and signs after an exponent.
            i += 1;
            while i < bytes.len() {
                let c = bytes[i];
                let sign = (c == b'+' || c == b'-') && matches!(bytes[i - 1], b'e' | b'E');
                if !(sign || is_word_byte(c) || c == b'.') {
                    break;
                }
                i += 1;
            }
            push(start, i, Expect::Scope("constant.numeric.ces"));
        } else if is_word_byte(b) {
            while i < bytes.len() && is_word_byte(bytes[i]) {
                i += 1;
            }
            if let Some(scope) = intended(&text[start..i]) {
                push(start, i, Expect::Scope(scope));
            }
        } else {
            i += 1;
        }
    }
    found
}

// ---- the comparison ----

/// Every way the grammar's scopes for `text` differ from the independent scan.
fn mismatches(grammar: &Grammar, file: &str, text: &str) -> Vec<String> {
    let scopes = tokenise(grammar, text);
    let mut problems = Vec::new();
    for e in expectations(text) {
        let bad = (e.start..e.end).find(|&at| {
            let stack = &scopes[at];
            match e.expect {
                Expect::Comment => {
                    !(stack.first().is_some_and(|s| s.starts_with("comment."))
                        && stack.iter().all(|s| {
                            s.starts_with("comment.")
                                || s.starts_with("punctuation.definition.comment")
                        }))
                }
                Expect::Str => {
                    !(stack.first().is_some_and(|s| s.starts_with("string."))
                        && stack.iter().all(|s| {
                            s.starts_with("string.")
                                || s.starts_with("punctuation.definition.string")
                                || s.starts_with("constant.character.escape")
                                || s.starts_with("constant.other.placeholder")
                        }))
                }
                Expect::Scope(scope) => {
                    stack.last() != Some(&scope)
                        || stack
                            .iter()
                            .any(|s| s.starts_with("comment.") || s.starts_with("string."))
                }
            }
        });
        if let Some(at) = bad {
            let line = text[..e.start].matches('\n').count() + 1;
            let col = e.start - text[..e.start].rfind('\n').map_or(0, |n| n + 1) + 1;
            let shown: String = text[e.start..e.end].chars().take(40).collect();
            problems.push(format!(
                "{file}:{line}:{col}: {shown:?} should be {:?}, but byte {} has scopes {:?}",
                e.expect,
                at - e.start,
                scopes[at]
            ));
        }
    }
    problems
}

fn grammar() -> Grammar {
    let value: Value = serde_json::from_str(GRAMMAR).expect("the grammar is valid JSON");
    compile(&value)
        .unwrap_or_else(|errors| panic!("the grammar is malformed:\n{}", errors.join("\n")))
}

fn ces_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            ces_files(&path, out);
        } else if path.extension().is_some_and(|x| x == "ces") {
            out.push(path);
        }
    }
}

// ---- the tests ----

#[test]
fn grammar_is_well_formed() {
    let value: Value = serde_json::from_str(GRAMMAR).expect("the grammar is valid JSON");
    assert!(compile(&value).is_ok(), "see grammar()");
    let grammar = grammar();
    assert!(
        grammar.rules.len() > 10,
        "the top level flattens to every rule"
    );
}

#[test]
fn sample_programs_are_scoped_as_intended() {
    let grammar = grammar();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs");
    let mut files = Vec::new();
    ces_files(&root, &mut files);
    files.sort();
    assert!(
        files
            .iter()
            .any(|f| f.parent().is_some_and(|p| p.ends_with("paper"))),
        "programs/paper is scanned too"
    );
    let mut problems = Vec::new();
    let mut seen = std::collections::BTreeMap::<String, usize>::new();
    let mut ces_word_in_comment = 0;
    for file in &files {
        let text = std::fs::read_to_string(file).expect("a readable program");
        let name = file
            .strip_prefix(&root)
            .unwrap_or(file)
            .display()
            .to_string();
        problems.extend(mismatches(&grammar, &name, &text));
        for e in expectations(&text) {
            let key = match e.expect {
                Expect::Comment => {
                    let body = &text[e.start..e.end];
                    let words = body.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'));
                    if body.contains("<-")
                        || words
                            .into_iter()
                            .any(|w| PROB_TYPES.contains(&w) || w == "probloop" || w == "fa")
                    {
                        ces_word_in_comment += 1;
                    }
                    "comment".to_string()
                }
                Expect::Str => "string".to_string(),
                Expect::Scope(scope) => scope.to_string(),
            };
            *seen.entry(key).or_default() += 1;
        }
    }
    assert!(
        problems.is_empty(),
        "{} mismatches between the grammar and the programs, the first ones:\n{}",
        problems.len(),
        problems[..problems.len().min(30)].join("\n")
    );
    // The corpus exercises every kind of check, so the comparison above was not vacuous.
    for kind in [
        "comment",
        "string",
        "keyword.control.directive.ces",
        "keyword.operator.bayes.ces",
        "keyword.operator.training.ces",
        "storage.type.probabilistic.ces",
        "storage.type.approximator.ces",
        "keyword.control.probloop.ces",
        "support.function.probabilistic.ces",
        "support.function.learning.ces",
        "support.function.hal.ces",
        "support.constant.approximator.ces",
        "constant.numeric.ces",
        "keyword.control.ces",
        "storage.type.ces",
    ] {
        assert!(seen.contains_key(kind), "no {kind} in programs/: {seen:?}");
    }
    assert!(
        ces_word_in_comment > 0,
        "some comment mentions a CES keyword or `<-`"
    );
}

/// The scopes of the `n`th occurrence of `needle` in `text`, at its first byte.
fn scopes_of<'g>(scopes: &[Vec<&'g str>], text: &str, needle: &str, n: usize) -> Vec<&'g str> {
    let at = text
        .match_indices(needle)
        .nth(n)
        .unwrap_or_else(|| panic!("{needle:?} occurs {n} times"))
        .0;
    scopes[at].clone()
}

const TRICKY: &str = r#"#include <stdio.h>
  #  define N 3 /* probint in a comment, with a <- and a # */
probint probint_x; float fa_out; fa net;
int main(void) {
    probfloat x = UNIFORM1D(0, 1), y;
    x = x # y;            // probloop # <- in a line comment
    net(x) <- y;
    if (n < -1 || n<<-1) printf("mean %d # <- \" probloop\n", '#');
    /* a block comment
       over lines: faset(net, step_size, 0.1); */ x = x#y;
    return .5e-3 + 0x1F + 10u;
}
"#;

#[test]
fn tricky_cases_are_scoped_as_intended() {
    let grammar = grammar();
    let problems = mismatches(&grammar, "tricky", TRICKY);
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    let scopes = tokenise(&grammar, TRICKY);
    let at = |needle, n| scopes_of(&scopes, TRICKY, needle, n);
    assert_eq!(at("probint", 0), ["comment.block.ces"]);
    assert_eq!(at("probint", 1), ["storage.type.probabilistic.ces"]);
    assert!(at("probint_x", 0).is_empty(), "an identifier is no keyword");
    assert!(at("fa_out", 0).is_empty());
    assert_eq!(at("fa", 1), ["storage.type.approximator.ces"]);
    assert_eq!(at("# y", 0), ["keyword.operator.bayes.ces"]);
    assert_eq!(at("#y", 0), ["keyword.operator.bayes.ces"]);
    assert_eq!(at("<- y", 0), ["keyword.operator.training.ces"]);
    assert_eq!(
        at("< -1", 0),
        ["keyword.operator.ces"],
        "`< -` is a comparison"
    );
    assert_eq!(at("<<-1", 0), ["keyword.operator.ces"], "`<<-` is a shift");
    assert_eq!(at("- in a line", 0), ["comment.line.double-slash.ces"]);
    assert_eq!(
        at("\\\"", 0),
        ["string.quoted.double.ces", "constant.character.escape.ces"]
    );
    assert_eq!(
        at("%d", 0),
        ["string.quoted.double.ces", "constant.other.placeholder.ces"]
    );
    assert_eq!(
        at("'#'", 0),
        [
            "string.quoted.single.ces",
            "punctuation.definition.string.begin.ces"
        ]
    );
    assert_eq!(at("faset", 0), ["comment.block.ces"]);
    assert_eq!(at("0x1F", 0), ["constant.numeric.ces"]);
    assert_eq!(
        at("<stdio.h>", 0),
        [
            "meta.preprocessor.include.ces",
            "string.quoted.other.lt-gt.include.ces"
        ]
    );
    assert_eq!(
        at("define", 0),
        ["meta.preprocessor.ces", "keyword.control.directive.ces"]
    );
}

/// The checks fail where the grammar is wrong: the comparison is not vacuous.
#[test]
fn broken_grammars_are_caught() {
    let original: Value = serde_json::from_str(GRAMMAR).expect("the grammar is valid JSON");
    let top_patterns = |g: &mut Value| {
        g.get_mut("patterns")
            .and_then(Value::as_array_mut)
            .expect("top-level patterns")
            .clone()
    };
    // Without the comment rules, keywords in comments are scoped as keywords.
    let mut no_comments = original.clone();
    let kept: Vec<Value> = top_patterns(&mut no_comments)
        .into_iter()
        .filter(|p| p.get("include") != Some(&Value::from("#comments")))
        .collect();
    no_comments["patterns"] = Value::from(kept);
    let grammar = compile(&no_comments).expect("still well-formed");
    assert!(!mismatches(&grammar, "tricky", TRICKY).is_empty());
    // With C's operators tried first, `<-` becomes `<` and `-`.
    let mut operators_first = original.clone();
    let mut list = top_patterns(&mut operators_first);
    list.insert(0, serde_json::json!({ "include": "#operators" }));
    operators_first["patterns"] = Value::from(list);
    let grammar = compile(&operators_first).expect("still well-formed");
    let problems = mismatches(&grammar, "tricky", TRICKY);
    assert!(
        problems.iter().any(|p| p.contains("training")),
        "{problems:?}"
    );
    // A pattern Rust's regex rejects, a lookbehind, an unknown key and a foreign scope.
    let mut bad = original.clone();
    bad["repository"]["numbers"]["match"] = Value::from("(?<=x)[0-9]+");
    bad["repository"]["operators"]["captrues"] = serde_json::json!({});
    bad["repository"]["punctuation"]["patterns"][0]["name"] = Value::from("punctuation.c");
    bad["repository"]["escapes"]["match"] = Value::from("\\\\(");
    let errors = compile(&bad).err().expect("malformed");
    assert_eq!(errors.len(), 4, "{errors:#?}");
}
