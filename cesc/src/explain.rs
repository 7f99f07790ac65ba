//! `cesc explain CODE`: what each diagnostic code means, why cesc reports it, and how to fix it.
//!
//! The explanations are one static table rather than a directory of markdown files: the table is
//! checked by the compiler (every entry has a code, a title, a text and an example or a reason
//! for not having one), needs no build script or file layout, and keeps everything in one place
//! next to the lookup. `cesc/tests/explain.rs` checks that the table and the codes used in
//! `cesc/src` agree, and that every example really produces its code.

/// The explanation of one diagnostic code.
#[derive(Debug)]
pub struct Explanation {
    /// `E0xxx` for an error, `W0xxx` for a warning.
    pub code: &'static str,
    /// One line, as `cesc explain --list` shows it.
    pub title: &'static str,
    /// What is wrong, why cesc rejects it, and how to fix it.
    pub text: &'static str,
    /// A minimal program that triggers the diagnostic.
    pub example: Option<Example>,
    /// Why there is no example, when `example` is `None`.
    pub no_example: Option<&'static str>,
}

/// A complete program: its file name decides the dialect (`.ces` is CES, `.c` plain C).
#[derive(Debug)]
pub struct Example {
    pub file_name: &'static str,
    pub source: &'static str,
}

/// The explanation of `code` (case-insensitive: `e0321` is `E0321`).
pub fn explain(code: &str) -> Option<&'static Explanation> {
    EXPLANATIONS
        .iter()
        .find(|e| e.code.eq_ignore_ascii_case(code.trim()))
}

/// Every explanation, in code order.
pub fn codes() -> impl Iterator<Item = &'static Explanation> {
    EXPLANATIONS.iter()
}

/// The explanation as `cesc explain CODE` prints it: title, paragraph (wrapped) and example.
pub fn render(e: &Explanation) -> String {
    let kind = if e.code.starts_with('W') {
        "warning"
    } else {
        "error"
    };
    let mut out = format!("{kind}[{}]: {}\n\n", e.code, e.title);
    out.push_str(&wrap(e.text, 80));
    match (&e.example, e.no_example) {
        (Some(example), _) => {
            out.push_str(&format!("\nExample ({}):\n\n", example.file_name));
            for line in example.source.lines() {
                if line.is_empty() {
                    out.push('\n');
                } else {
                    out.push_str(&format!("    {line}\n"));
                }
            }
        }
        (None, Some(reason)) => {
            out.push('\n');
            out.push_str(&wrap(&format!("No example: {reason}."), 80));
        }
        (None, None) => {}
    }
    out
}

/// Every code with its title, one a line (`cesc explain --list`).
pub fn list() -> String {
    codes()
        .map(|e| format!("{}  {}\n", e.code, e.title))
        .collect()
}

/// `text` broken into lines of at most `width` columns (a longer word gets a line of its own).
fn wrap(text: &str, width: usize) -> String {
    let mut out = String::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            out.push_str(&line);
            out.push('\n');
            line.clear();
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        out.push_str(&line);
        out.push('\n');
    }
    out
}

const fn ex(
    code: &'static str,
    title: &'static str,
    text: &'static str,
    file_name: &'static str,
    source: &'static str,
) -> Explanation {
    Explanation {
        code,
        title,
        text,
        example: Some(Example { file_name, source }),
        no_example: None,
    }
}

static EXPLANATIONS: &[Explanation] = &[
    // ---- Lexer -------------------------------------------------------------------------------
    ex(
        "E0001",
        "stray character in program",
        "The source contains a character that is not part of any C token, such as `@`, a \
         backtick or a non-ASCII letter outside a string or comment. C compilers reject it too. \
         Remove it, or put it inside a string literal or a comment.",
        "e0001.c",
        "int main(void) {\n    int a = 1 @ 2;\n    return a;\n}\n",
    ),
    ex(
        "E0002",
        "unterminated string or character constant",
        "A string literal or character constant has no closing quote before the end of the \
         line. C does not let a literal span lines. Add the missing `\"` or `'`; to continue a \
         long string on the next line, close it and start a new literal (adjacent literals are \
         joined), or end the line with a backslash.",
        "e0002.c",
        "int main(void) {\n    char *s = \"hello;\n    return 0;\n}\n",
    ),
    ex(
        "E0003",
        "unterminated comment",
        "A `/*` comment is never closed with `*/`, so it would swallow the rest of the file. \
         Close it. Note that `/* ... */` comments do not nest: a `*/` inside ends the outer \
         comment.",
        "e0003.c",
        "int main(void) {\n    return 0; /* the end\n}\n",
    ),
    // ---- Preprocessor ------------------------------------------------------------------------
    ex(
        "E0010",
        "unterminated conditional directive",
        "An `#if`, `#ifdef` or `#ifndef` has no matching `#endif` before the end of the file, so \
         the preprocessor cannot tell where the conditional part ends. Add the `#endif` (the \
         error points at the `#if` it belongs to).",
        "e0010.c",
        "#ifdef DEBUG\nint debug = 1;\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0011",
        "`#else`, `#elif` or `#endif` without matching `#if`",
        "An `#else`, `#elif` or `#endif` appears where no conditional is open, or an `#elif` or \
         a second `#else` follows the `#else` of its conditional. Remove the extra directive or \
         add the `#if` it was meant to close; keep `#else` last in each conditional.",
        "e0011.c",
        "int main(void) {\n    return 0;\n}\n#endif\n",
    ),
    ex(
        "E0013",
        "`#error` directive reached",
        "The preprocessor reached an active `#error` directive, which exists to stop the \
         compilation with its message (usually because a configuration macro is missing or \
         wrong). Read the message: define the macro it asks for (`-D NAME`), or change the \
         conditionals around the `#error`.",
        "e0013.c",
        "#ifndef BOARD\n#error define BOARD for your target\n#endif\n\nint main(void) {\n    \
         return 0;\n}\n",
    ),
    ex(
        "E0014",
        "unknown or unsupported preprocessor directive",
        "cesc's preprocessor knows `#include`, `#define`, `#undef`, `#if`, `#ifdef`, `#ifndef`, \
         `#elif`, `#else`, `#endif`, `#error`, `#warning` and `#pragma` (of which it uses `#pragma \
         once`). Any other directive (`#line`, `#ident`, a misspelling such as `#inlcude`) is \
         rejected rather than silently ignored. Remove it or spell it correctly.",
        "e0014.c",
        "#ident \"version 1\"\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0015",
        "malformed `#define`",
        "A `#define` has no macro name, its parameter list is not closed with `)`, or a \
         parameter is not a name (for example a number or a misplaced comma). Write \
         `#define NAME body` or `#define NAME(a, b) body`, with the `(` directly after the name.",
        "e0015.c",
        "#define MAX(a, 2) a\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0016",
        "`#` or `##` in a macro body",
        "Stringizing (`#x`) and token pasting (`a ## b`) in macro bodies are not supported by \
         cesc (docs/memory-model.md, \"Not supported\"). Write the string or the pasted name out \
         by hand, or use a function or an `enum` instead of the macro.",
        "e0016.c",
        "#define NAME(x) #x\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0017",
        "malformed `#include`",
        "An `#include` must be followed by `\"FILE\"` or `<FILE>`. The name is missing, the `>` \
         is missing, or something else (a bare word) follows `#include`. Quote the header's name.",
        "e0017.c",
        "#include stdio.h\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0018",
        "header not found, or included too deeply",
        "The file named by `#include` exists neither next to the including file nor in an \
         include directory (`-I DIR`), and it is not one of the headers cesc provides (stdio.h, \
         stdlib.h, math.h, string.h, ctype.h, limits.h, stddef.h, ces.h). Or headers include \
         each other so deeply that a header probably includes itself: guard it with `#ifndef` \
         or `#pragma once`. Fix the name, pass the directory with `-I`, or add the guard.",
        "e0018.c",
        "#include \"sensors.h\"\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0019",
        "invalid `#if` condition",
        "The condition of an `#if` or `#elif` is not a valid integer constant expression (a \
         missing operand, an unbalanced parenthesis, a division by zero), or `#ifdef`, `#ifndef` \
         or `defined` lacks the macro name. Preprocessor conditions may only use integer \
         constants, macros, `defined(NAME)` and C's operators; fix the expression.",
        "e0019.c",
        "#if 1 +\nint x;\n#endif\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0020",
        "wrong macro invocation",
        "A function-like macro is called with a different number of arguments than it has \
         parameters, or its argument list is never closed with `)`. Remember that a comma that \
         is not inside parentheses separates arguments. Pass exactly the arguments the \
         `#define` names.",
        "e0020.c",
        "#define MAX(a, b) ((a) > (b) ? (a) : (b))\n\nint main(void) {\n    return MAX(1);\n}\n",
    ),
    // ---- Parser ------------------------------------------------------------------------------
    ex(
        "E0100",
        "syntax error",
        "The parser found a token that cannot continue the program here (or the file ended \
         early, often because a `}` or `)` is missing). The message lists what it expected. \
         Check the brackets and the statement before the error; the real mistake is often just \
         before the place shown.",
        "e0100.c",
        "int main(void) {\n    int x = (1 + 2;\n    return x;\n}\n",
    ),
    ex(
        "E0101",
        "expected `;`",
        "A declaration or statement is not ended with `;`. The error points at the end of the \
         statement that lacks it, not at the next line where the parser noticed. Add the `;`.",
        "e0101.c",
        "int main(void) {\n    int x = 1\n    return x;\n}\n",
    ),
    ex(
        "E0102",
        "`goto` or `union` where the grammar cannot accept it",
        "cesc does not support `goto` or unions (docs/memory-model.md, \"Not supported\": Rust \
         has no unstructured jumps and no safe way to reinterpret memory). This error appears \
         when such a keyword stops the parser (elsewhere they are reported as E0305 and \
         E0206). Use loops with `break`/`continue` or a flag instead of `goto`, and a `struct` \
         (or separate variables) instead of a union.",
        "e0102.c",
        "int main(void) {\n    int x = goto;\n    return x;\n}\n",
    ),
    // ---- Declarations ------------------------------------------------------------------------
    ex(
        "E0201",
        "redefinition",
        "A name is declared twice in the same scope with different meanings, a function is \
         defined twice, a `struct` tag is defined twice, or a struct has two members of the same \
         name. C forbids all of these. Rename one of them, or remove the duplicate. (Repeating a \
         compatible declaration, such as a prototype before the definition, is fine.)",
        "e0201.c",
        "int main(void) {\n    int x = 1;\n    float x = 2.0;\n    return 0;\n}\n",
    ),
    ex(
        "E0202",
        "invalid combination of type specifiers",
        "A declaration names two types (`int float x;`), combines `signed` and `unsigned`, or \
         applies `long`, `short`, `signed` or `unsigned` to a type they cannot modify (such as \
         `float` or a struct). Write a single C type, for example `unsigned long x;`.",
        "e0202.c",
        "int main(void) {\n    int float x;\n    return 0;\n}\n",
    ),
    ex(
        "E0203",
        "`long double` is not supported",
        "cesc maps C's types onto Rust's, and Rust has no extended-precision floating type, so \
         `long double` is rejected (docs/memory-model.md). Use `double`.",
        "e0203.c",
        "long double pi = 3.14159;\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0204",
        "declaration has no type",
        "A declaration has no type specifier. cesc keeps C89's implicit `int` where old code \
         relies on it (`static x;`, `const x = 1;`, `unsigned x;`, a function definition such as \
         `main()`), but a declaration with nothing but a qualifier like `volatile` names no type \
         at all (C99 removed implicit `int`). Write the type: `volatile int x = 1;`.",
        "e0204.c",
        "int main(void) {\n    volatile x = 1;\n    return 0;\n}\n",
    ),
    ex(
        "E0205",
        "name used as a type is not a type",
        "A declaration uses a `typedef` name that is not visible here: it was declared inside \
         another function or block, whose scope has ended (the parser reads the name as a type \
         because some `typedef` declared it, but scopes apply to typedefs as to variables). Move \
         the `typedef` to file scope, or declare it in this block.",
        "e0205.c",
        "void setup(void) {\n    typedef int meters;\n}\n\nint main(void) {\n    meters x;\n    \
         return 0;\n}\n",
    ),
    ex(
        "E0206",
        "unions are not supported",
        "cesc compiles C to safe Rust, where memory cannot be reinterpreted as another type, so \
         `union` is not supported (docs/memory-model.md, \"Not supported\"). Use a `struct` \
         with one member per alternative (and a tag saying which one is valid), or separate \
         variables.",
        "e0206.c",
        "union number {\n    int i;\n    float f;\n};\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0208",
        "incomplete type",
        "A variable or struct member has a type whose size is not known: a `struct` that is \
         only declared (`struct node;`) or not defined yet, or `void`-like incomplete types. C \
         needs the full definition to lay out the object. Define the struct before this point, \
         or use a pointer to it (`struct node *next;`).",
        "e0208.c",
        "struct point;\n\nint main(void) {\n    struct point p;\n    return 0;\n}\n",
    ),
    ex(
        "E0209",
        "unknown `enum`",
        "`enum NAME` names an enumeration that is not declared. Unlike structs, C has no \
         forward declarations of enums. Define the `enum` (with its enumerators) before using \
         it, or fix the spelling of the tag.",
        "e0209.c",
        "enum colour c;\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0210",
        "array size is not positive",
        "An array is declared with a size of zero or less. C requires at least one element \
         (zero-length arrays are a GNU extension). Give the array a positive size, or use a \
         pointer if the storage lives elsewhere.",
        "e0210.c",
        "int buffer[0];\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0211",
        "array of functions, or function returning an array or function",
        "C has no arrays of functions, and a function cannot return an array or a function. \
         Return a struct that contains the array, fill in an array the caller passes, or return \
         a pointer to its first element.",
        "e0211.c",
        "int table(void)[3];\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0212",
        "function pointers are not supported",
        "cesc does not support function pointers: declaring one, using a function's name as a \
         value, or calling through an expression instead of a function name \
         (docs/memory-model.md, \"Not supported\"). Call functions by name; to choose between \
         several, use a `switch` on an integer code.",
        "e0212.c",
        "int twice(int x) {\n    return 2 * x;\n}\n\nint main(void) {\n    int (*f)(int);\n    \
         return 0;\n}\n",
    ),
    ex(
        "E0213",
        "parameter has type `void`",
        "A parameter is declared `void` together with other parameters, or with a name. In C, \
         `(void)` on its own means \"no parameters\"; `void` is not a type a parameter can have. \
         Remove the `void`, or write `(void)` alone.",
        "e0213.c",
        "int f(int a, void);\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0214",
        "a function cannot be initialised",
        "A function declaration has an initializer (`= ...`). Only variables can be \
         initialised; a function gets its body in a definition `int f(void) { ... }`. Remove \
         the initializer, or, if you meant a variable, fix the declarator.",
        "e0214.c",
        "int f(void) = 0;\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0215",
        "variable declared `void`",
        "A variable has type `void`, which has no values. Give it a real type; for an untyped \
         pointer, write `void *p`.",
        "e0215.c",
        "int main(void) {\n    void x;\n    return 0;\n}\n",
    ),
    ex(
        "E0216",
        "`extern` declaration inside a function",
        "cesc does not support `extern` declarations at block scope: every global is declared \
         at file scope. Move the `extern` declaration (or the variable's definition) to file \
         scope, before the function.",
        "e0216.c",
        "int ticks = 3;\n\nint main(void) {\n    extern int ticks;\n    return 0;\n}\n",
    ),
    ex(
        "E0217",
        "static initializer is not a constant",
        "A global or `static` variable is initialised with an expression that is not a \
         compile-time constant (a variable, a function call), or with an address (`&x`, a \
         string or array used as a pointer). C requires constants there, and cesc does not \
         support address constants in static initializers (docs/memory-model.md). Initialise \
         it with a constant, or assign it at the start of `main`.",
        "e0217.c",
        "int x;\nint *p = &x;\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0218",
        "expected a function definition",
        "A body `{ ... }` follows a declarator that does not declare a function (for example a \
         variable's name, or `()` forgotten). Only functions have bodies. Add the parameter list, \
         `int f(void) { ... }`, or end the variable's declaration with `;`.",
        "e0218.c",
        "int x {\n    return 0;\n}\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0219",
        "defining a variadic function",
        "cesc can call C's variadic library functions (`printf`, ...) but cannot define a \
         function with `...`: safe Rust has no `va_list` (docs/memory-model.md, \"Not \
         supported\"). Pass an array and its length instead, or write one function per case.",
        "e0219.c",
        "int sum(int n, ...) {\n    return n;\n}\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0220",
        "parameter name omitted in a function definition",
        "In a function definition every parameter needs a name (C allows omitting it only in \
         prototypes, until C23). Name the parameter; if it is unused, any name will do.",
        "e0220.c",
        "int f(int) {\n    return 0;\n}\n\nint main(void) {\n    return 0;\n}\n",
    ),
    ex(
        "E0221",
        "invalid array initializer",
        "An array is initialised with a string literal longer than the array (C compilers reject \
         or warn about it; cesc rejects it, as the string would lose characters), or with a single \
         expression instead of a brace-enclosed list. Make the array larger (or leave its size \
         empty: `char s[] = \"...\";`), or write `{ ... }`.",
        "e0221.c",
        "int main(void) {\n    char name[3] = \"robot\";\n    return 0;\n}\n",
    ),
    ex(
        "E0222",
        "too many or too few initializer elements",
        "A brace-enclosed initializer has more elements than the array or struct has room for, \
         or a scalar is initialised with empty braces `{}`. Remove the extra elements, enlarge \
         the array, or give the scalar a value.",
        "e0222.c",
        "int main(void) {\n    int a[2] = {1, 2, 3};\n    return 0;\n}\n",
    ),
    ex(
        "E0230",
        "function declared and called but never defined",
        "A function has a prototype and is called, but the program never defines it. cesc \
         compiles a whole program from one translation unit, with no linker to find the \
         function elsewhere, so its body must be in the program (or in a header it includes). \
         Define the function, or remove the call.",
        "e0230.c",
        "int read_sensor(void);\n\nint main(void) {\n    return read_sensor();\n}\n",
    ),
    Explanation {
        code: "E0231",
        title: "program without a `main` function",
        text: "`cesc run` builds an executable, and an executable starts at `main`, but the file \
               defines no function of that name (an empty file, or a misspelt `main`). Define \
               `main`. A file of functions alone is fine for `cesc check` and `cesc build`, whose \
               Rust a program of your own can call.",
        example: None,
        no_example: Some(
            "only `cesc run` asks for `main`; the examples here are checked as `cesc build` \
             compiles them, which takes a file of functions alone",
        ),
    },
    // ---- Statements and expressions ----------------------------------------------------------
    ex(
        "E0301",
        "scalar required",
        "A condition (`if`, `while`, `for`, `?:`) or an operand of `!`, `&&` or `||` has a \
         struct or array type, which has no truth value. C only tests numbers and pointers. \
         Test a member, or compare explicitly.",
        "e0301.c",
        "struct pair {\n    int a, b;\n};\n\nint main(void) {\n    struct pair p = {1, 2};\n    \
         if (p)\n        return 1;\n    return 0;\n}\n",
    ),
    ex(
        "E0302",
        "`case` or `default` outside a switch",
        "A `case` or `default` label appears outside any `switch` statement (often because a \
         `}` closed the switch too early). Move it into the switch's body.",
        "e0302.c",
        "int main(void) {\n    case 1:\n        return 0;\n}\n",
    ),
    ex(
        "E0303",
        "`break` or `continue` with nothing to leave",
        "`break` is only allowed inside a loop or `switch`, `continue` only inside a loop. In \
         CES, they also cannot leave a probloop body (§2.9): the body runs once per value of the \
         in-variables, and each run ends at the end of the body (docs/language.md, \
         \"probloop\"). Loops inside the body may use them as usual. Remove the statement, or \
         restructure with a flag.",
        "e0303.c",
        "int main(void) {\n    break;\n    return 0;\n}\n",
    ),
    ex(
        "E0304",
        "`return` with a value in a `void` function",
        "A function declared to return `void` returns a value. Either drop the value \
         (`return;`), or declare the function to return the value's type.",
        "e0304.c",
        "void stop(void) {\n    return 1;\n}\n\nint main(void) {\n    stop();\n    return 0;\n}\n",
    ),
    ex(
        "E0305",
        "`goto` and labels are not supported",
        "Rust has no unstructured jumps, so cesc does not support `goto` or statement labels \
         (docs/memory-model.md, \"Not supported\"). Use loops with `break` and `continue`, a \
         flag variable, or an early `return` from a helper function.",
        "e0305.c",
        "int main(void) {\n    goto done;\ndone:\n    return 0;\n}\n",
    ),
    ex(
        "E0306",
        "switch on a non-integer",
        "The controlling expression of a `switch` must have an integer type (including `char` \
         and enums); C does not switch on floats, pointers or structs. Convert it to an integer \
         first, or use `if`/`else if`.",
        "e0306.c",
        "int main(void) {\n    float speed = 1.5;\n    switch (speed) {\n    default:\n        \
         break;\n    }\n    return 0;\n}\n",
    ),
    ex(
        "E0307",
        "duplicate `case` value or `default`",
        "Two `case` labels of one switch have the same value, or the switch has two `default` \
         labels, so the jump target would be ambiguous. Remove or change one of them.",
        "e0307.c",
        "int main(void) {\n    int n = 1;\n    switch (n) {\n    case 1:\n        break;\n    \
         case 1:\n        break;\n    }\n    return 0;\n}\n",
    ),
    ex(
        "E0308",
        "initialised aggregate declared in a switch body",
        "An array or struct with an initializer list (or a string) is declared directly in a \
         `switch` body. cesc makes such declarations visible to every later case by hoisting \
         them out of the cases, and turns their initializer into an assignment at the point of \
         declaration; arrays and structs cannot be assigned that way. Declare the variable \
         before the `switch`, or put the case's statements in a block `{ ... }`.",
        "e0308.c",
        "int main(void) {\n    int n = 1;\n    switch (n) {\n        int a[2] = {1, 2};\n    \
         case 1:\n        return a[0];\n    }\n    return 0;\n}\n",
    ),
    ex(
        "E0309",
        "expression is not an integer constant",
        "A place that needs an integer known at compile time (a `case` label, an array size, an \
         enumerator's value) has an expression that uses a \
         variable or a function call. Use a literal, an enumerator or a macro instead.",
        "e0309.c",
        "int main(void) {\n    int n = 1, k = 1;\n    switch (n) {\n    case k:\n        \
         break;\n    }\n    return 0;\n}\n",
    ),
    ex(
        "E0310",
        "invalid constant",
        "An integer, floating, character or string constant cannot be read: an octal number \
         with the digit 8 or 9, an empty character constant `''`, or an unknown escape sequence such as `\\q`. Fix the literal (`010` is \
         octal 8 in C; write `10` for ten).",
        "e0310.c",
        "int main(void) {\n    int n = 09;\n    return n;\n}\n",
    ),
    ex(
        "E0311",
        "branches of `?:` have incompatible types",
        "The second and third operands of `c ? a : b` have types that C cannot bring to one \
         type (for example a pointer and a float, or two different structs). Convert one branch \
         explicitly, or use an `if`.",
        "e0311.c",
        "int main(void) {\n    int *p = 0;\n    float f = 1.0;\n    int c = 1;\n    \
         c ? p : f;\n    return 0;\n}\n",
    ),
    ex(
        "E0312",
        "invalid subscript",
        "`a[i]` needs an array or pointer `a` and an integer `i`. Either the value indexed is \
         neither (an `int`, a struct), or the index is not an integer (a float). Index an array, \
         and cast a float index to `int` if that is what you mean.",
        "e0312.c",
        "int main(void) {\n    int x = 0;\n    return x[1];\n}\n",
    ),
    ex(
        "E0313",
        "member access on a non-struct",
        "`.` needs a struct (or, in CES, a compound) on its left and `->` a pointer to one. Use \
         `.` for a struct value and `->` for a pointer, and check the variable's type.",
        "e0313.c",
        "int main(void) {\n    int x = 0;\n    return x.value;\n}\n",
    ),
    ex(
        "E0314",
        "invalid cast",
        "The cast converts between types C cannot convert, such as a struct to a number, a \
         number to a struct, or a float to a pointer. In CES (§2.4), a cast makes a \
         distribution of a number or of another distribution, or the mean of a distribution, \
         but a compound can only be cast to its own type, and a distribution not to a pointer \
         or struct. Convert member by member, or reconsider the types.",
        "e0314.c",
        "struct pair {\n    int a, b;\n};\n\nint main(void) {\n    struct pair p = {1, 2};\n    \
         return (int) p;\n}\n",
    ),
    ex(
        "E0315",
        "`sizeof` of an incomplete type",
        "`sizeof` is applied to a type whose size is unknown: `void`, or a struct that is only \
         declared. Define the struct before the `sizeof`, or take the size of a complete type.",
        "e0315.c",
        "struct node;\n\nint main(void) {\n    return sizeof(struct node);\n}\n",
    ),
    Explanation {
        code: "E0316",
        title: "type name used as a value",
        text: "A `typedef` name appears where an expression is expected. Types are not values; to \
               get the size of a type, write `sizeof(T)`, and to convert a value, write \
               `(T) value`.",
        example: None,
        no_example: Some(
            "the parser classifies every name declared by `typedef` as a type name from its \
             declaration on, so a typedef name in an expression is already a syntax error \
             (E0100 or E0101); the checker's E0316 is a safeguard for the same mistake",
        ),
    },
    ex(
        "E0317",
        "use of undeclared identifier",
        "A name is used that is not declared in this scope (or is declared only later, or in \
         another block that has ended). Declare it before the use, or fix the spelling. In a \
         plain `.c` file the CES keywords and builtins are not available: rename the file to \
         `.ces` if the program is CES.",
        "e0317.c",
        "int main(void) {\n    return count;\n}\n",
    ),
    ex(
        "E0318",
        "no such member",
        "The struct (or CES compound) has no member of this name. Check the spelling and the \
         struct's definition.",
        "e0318.c",
        "struct pair {\n    int a, b;\n};\n\nint main(void) {\n    struct pair p = {1, 2};\n    \
         return p.c;\n}\n",
    ),
    ex(
        "E0319",
        "call to undeclared function",
        "A function is called before any declaration of it. C89 assumed such a function returns \
         `int`; C99 removed the rule and cesc requires a prototype, so that it can check and \
         convert the arguments. Define the function above the call, add a prototype, or include \
         the header that declares it.",
        "e0319.c",
        "int main(void) {\n    return helper(1);\n}\n\nint helper(int x) {\n    return x;\n}\n",
    ),
    ex(
        "E0320",
        "called object is not a function",
        "Something that is not a function, such as a variable, is called with `( ... )`. Perhaps \
         a local variable hides a function of the same name. Rename one of them.",
        "e0320.c",
        "int main(void) {\n    int speed = 3;\n    return speed(2);\n}\n",
    ),
    ex(
        "E0321",
        "wrong number of arguments",
        "A function, builtin (such as `mean`, `probtrunc`, `UNIFORM1D`, a robot interface call), \
         or CES function approximator is called with a different number of arguments than it \
         takes. cesc requires prototypes and checks every call against them. Pass exactly the \
         parameters the declaration lists (an approximator takes one argument, its input \
         vector, §3.1).",
        "e0321.c",
        "int add(int a, int b) {\n    return a + b;\n}\n\nint main(void) {\n    return add(1);\n}\n",
    ),
    ex(
        "E0322",
        "address of an rvalue",
        "`&` is applied to a value that is not stored anywhere, such as a constant, a \
         computation or a function call's result. Only variables, array elements and members \
         have addresses. Store the value in a variable first and take its address.",
        "e0322.c",
        "int main(void) {\n    int x = 1;\n    int *p = &(x + 1);\n    return 0;\n}\n",
    ),
    ex(
        "E0323",
        "dereference of a non-pointer",
        "Unary `*` is applied to something that is not a pointer to an object (an integer, a \
         struct, a `void *`). Dereference a pointer; cast a `void *` to the pointed-to type \
         first.",
        "e0323.c",
        "int main(void) {\n    int x = 1;\n    return *x;\n}\n",
    ),
    ex(
        "E0324",
        "invalid `++` or `--`",
        "`++` and `--` need a number or a pointer. In CES they are also rejected on \
         distributions: incrementing a distribution is a value-by-value operation (§2.3), \
         written `x = x + 1;` (or inside a probloop). Use the explicit assignment.",
        "e0324.ces",
        "int main() {\n    probint x = {{1, 0.5}, {2, 0.5}};\n    x++;\n    return 0;\n}\n",
    ),
    ex(
        "E0325",
        "invalid operand to a unary operator",
        "A unary operator is applied to an operand of the wrong type: `~` to a float, `-` or \
         `+` to a pointer or struct, `~` to a `probfloat`. Convert the operand first, or use an \
         operator that applies to its type.",
        "e0325.c",
        "int main(void) {\n    float f = 1.5;\n    int x = ~f;\n    return x;\n}\n",
    ),
    ex(
        "E0326",
        "expression is not assignable",
        "The left side of an assignment is not a variable, array element or member (a constant, \
         a computation, a function call's result), or it is a whole array: C cannot assign \
         arrays. Assign to a variable; copy arrays element by element (or with `memcpy`).",
        "e0326.c",
        "int main(void) {\n    int a[2], b[2] = {1, 2};\n    a = b;\n    return 0;\n}\n",
    ),
    ex(
        "E0327",
        "assignment to a `const` variable",
        "The variable (or the variable whose element or member is assigned) is declared \
         `const`, so it cannot change after initialisation. Remove the `const`, or assign a \
         different variable.",
        "e0327.c",
        "int main(void) {\n    const int limit = 10;\n    limit = 20;\n    return limit;\n}\n",
    ),
    ex(
        "E0328",
        "compound assignment to a place with side effects",
        "A compound assignment such as `+=` to a pointer, or to a CES distribution, names its \
         place with side effects (`p[i++] += 1`). cesc lowers these to a read and a write of \
         the place, which would run its side effects twice, so it rejects them. Compute the index in a separate \
         statement: `p[i] += 1; i++;`.",
        "e0328.c",
        "int main(void) {\n    int buf[4];\n    int *ps[2];\n    int i = 0;\n    ps[0] = buf;\n    \
         ps[i++] += 1;\n    return 0;\n}\n",
    ),
    ex(
        "E0329",
        "invalid operands to a binary operator",
        "The operands of a binary operator have types it cannot combine: a struct in \
         arithmetic, two pointers added, pointers of different types subtracted, `%` or bitwise \
         operators on floats (also on `probfloat`, §2.3). Convert the operands, or operate on \
         members.",
        "e0329.c",
        "int main(void) {\n    int a = 1, b = 2;\n    int *p = &a, *q = &b;\n    p + q;\n    \
         return 0;\n}\n",
    ),
    ex(
        "E0330",
        "incompatible types",
        "A value is assigned, initialised, passed or returned where C cannot convert it to the \
         expected type (a struct to an `int`, a float to a pointer, two different structs). \
         Pass the right type, a member, or convert explicitly where C allows it.",
        "e0330.c",
        "struct pair {\n    int a, b;\n};\n\nint main(void) {\n    struct pair p = {1, 2};\n    \
         int x = p;\n    return x;\n}\n",
    ),
    // ---- CES: probabilistic computation ------------------------------------------------------
    ex(
        "E0350",
        "compound field is not probabilistic",
        "A compound (§2.8) is a joint distribution over its fields, so every field must be \
         probabilistic: `probchar`, `probint`, `probfloat` or `probbool`. Make the field \
         probabilistic, or keep conventional data in a separate variable or a `struct`.",
        "e0350.ces",
        "int main() {\n    compound { probfloat x; int count; } c;\n    return 0;\n}\n",
    ),
    ex(
        "E0351",
        "list constant assigned to a non-probabilistic variable",
        "A list constant `{{value, probability}, ...}` (§2.2, eq. 2) defines a distribution; it \
         can only be assigned to (or initialise) a probabilistic variable, and cannot appear in \
         other expressions. Declare the variable `probint`, `probfloat`, ... (for a plain array, \
         use an ordinary initializer `{1, 2}`).",
        "e0351.ces",
        "int main() {\n    int x;\n    x = {{1, 0.5}, {2, 0.5}};\n    return 0;\n}\n",
    ),
    ex(
        "E0352",
        "malformed list constant",
        "Each element of a list constant (§2.2, eq. 2) is a pair `{value, probability}` whose \
         probability is a number, and the list needs at least one pair. Write, for example, \
         `x = {{1, 0.5}, {2, 0.5}};`.",
        "e0352.ces",
        "int main() {\n    probint x = {{1, 0.5}, 2};\n    return 0;\n}\n",
    ),
    ex(
        "E0353",
        "negative probability",
        "A probability in a list constant (§2.2) is a negative constant. Probabilities must be \
         non-negative (they need not sum to 1: cesc normalises them, docs/language.md). A \
         negative probability computed at run time is a runtime fault. Fix the number.",
        "e0353.ces",
        "int main() {\n    probint x;\n    x = {{1, 0.5}, {2, -0.5}};\n    return 0;\n}\n",
    ),
    ex(
        "E0354",
        "`UNIFORM3D` not assigned to a three-field compound",
        "`UNIFORM3D(lo1, hi1, lo2, hi2, lo3, hi3)` (§2.2) is the product of three uniform \
         distributions, a joint distribution over three values, so it can only be assigned to \
         a compound of three fields. Declare such a compound \
         (`compound { probfloat x, y, theta; } pose;`), or use `UNIFORM1D` for one variable.",
        "e0354.ces",
        "int main() {\n    probfloat x;\n    x = UNIFORM3D(0.0, 1.0, 0.0, 1.0, 0.0, 1.0);\n    \
         return 0;\n}\n",
    ),
    ex(
        "E0355",
        "distribution used as a conventional value",
        "A distribution is assigned, passed or returned where a conventional number is \
         expected. CES converts a distribution to a number only explicitly (§2.4): a cast \
         `(float) y` gives its mean, and `mean(y)`, `ml(y)`, `median(y)` other statistics. Write \
         the one you mean.",
        "e0355.ces",
        "int main() {\n    probfloat y = UNIFORM1D(0.0, 1.0);\n    float x;\n    x = y;\n    \
         return 0;\n}\n",
    ),
    ex(
        "E0356",
        "statistic of something that is not a one-dimensional distribution",
        "`mean`, `ml`, `median` and `variance` (§2.4) summarise a one-dimensional distribution. \
         A compound is a joint distribution over several values, and a conventional value has \
         no distribution. Take a marginal first, `mean(pose.x)`, or use the value directly.",
        "e0356.ces",
        "int main() {\n    compound { probfloat x, y; } pose;\n    float m;\n    \
         m = mean(pose);\n    return 0;\n}\n",
    ),
    ex(
        "E0357",
        "element-wise operation on a whole compound",
        "Arithmetic, unary operators and math functions apply to distributions value by value \
         (§2.3), but the paper defines no such arithmetic on a whole compound (§2.8; \
         docs/language.md, \"Compounds\"). Use a probloop over the compound, which sees it as a \
         struct of its fields' values, or work on a marginal with `.`.",
        "e0357.ces",
        "int main() {\n    compound { probfloat x, y; } pose, moved;\n    moved = -pose;\n    \
         return 0;\n}\n",
    ),
    ex(
        "E0358",
        "invalid operands to the Bayes operator `#`",
        "`x # y` (§2.10, eq. 18) is the normalised pointwise product of two distributions over \
         one domain. Both operands must be distributions (a conventional number is not), of \
         the same kind: two one-dimensional distributions (a probint and a probfloat combine as \
         probfloats) or two compounds of the same type. Convert the operand to a distribution \
         of the other's kind.",
        "e0358.ces",
        "int main() {\n    probfloat y = NORMAL1D(0.0, 1.0);\n    int *p = 0;\n    y = y # p;\n    \
         return 0;\n}\n",
    ),
    ex(
        "E0359",
        "probabilistic index into something that is not an array of distributions",
        "Indexing with a `probint` (§2.6) mixes the array's elements weighted by the index's \
         probabilities, so it needs an array whose elements are distributions. For an array of \
         conventional values, run a probloop over the index and index it with the index's \
         conventional value inside, or make the array's elements probabilistic.",
        "e0359.ces",
        "int main() {\n    int table[3] = {1, 2, 3};\n    probint k = UNIFORM1D(0, 3);\n    \
         probint v;\n    v = table[k];\n    return 0;\n}\n",
    ),
    ex(
        "E0360",
        "distribution builtin applied to a conventional value",
        "`mean`, `ml`, `median`, `variance`, `prob`, `probtrunc`, `inverse` and `probprint` \
         (§2.4–2.5) operate on a distribution, and the argument is a conventional value. Pass a probabilistic variable (a conventional value is its own mean).",
        "e0360.ces",
        "int main() {\n    float x = 1.0;\n    float m;\n    m = median(x);\n    return 0;\n}\n",
    ),
    ex(
        "E0361",
        "truncation bound outside [0, 1]",
        "`probtrunc(y, bound)` (§2.5, eq. 7) removes the values whose probability is below \
         `bound` times the largest probability, so the bound is a fraction between 0 and 1. A \
         constant outside that range is rejected; a computed one is a runtime fault. Use a \
         bound such as 0.01.",
        "e0361.ces",
        "int main() {\n    probfloat y = {{1, 0.5}, {2, 0.5}};\n    y = probtrunc(&y, 1.5);\n    \
         return 0;\n}\n",
    ),
    ex(
        "E0362",
        "function called with a distribution",
        "Only the math functions of `<math.h>` that take floating arguments (`sin`, `sqrt`, \
         `atan2`, ...) are applied to distributions value by value (§2.3). A user function, or \
         a library function taking integers or pointers, takes conventional values. Call it \
         inside a probloop, once per value, or declare the function with probabilistic \
         parameters.",
        "e0362.ces",
        "int twice(int v) {\n    return 2 * v;\n}\n\nint main() {\n    probint x = {{1, 0.5}, \
         {2, 0.5}};\n    probint y;\n    y = twice(x);\n    return 0;\n}\n",
    ),
    ex(
        "E0363",
        "invalid assignment to `prob_dist_resolution`",
        "`prob_dist_resolution` is the number of cells a continuous distribution is divided \
         into, per dimension (docs/language.md, \"Probabilistic types\"). It is a system \
         variable: it can only be assigned with plain `=`, and a constant below 1 is rejected \
         (a computed one is a runtime fault). Assign a positive integer.",
        "e0363.ces",
        "int main() {\n    prob_dist_resolution = 0;\n    return 0;\n}\n",
    ),
    ex(
        "E0364",
        "probloop out-variable is not probabilistic",
        "The out-list of a probloop (§2.9) names the distributions the loop collects from its \
         iterations (eqs. 16–17); a conventional variable has no place for one value per \
         iteration. Declare the out-variable probabilistic; a conventional variable can only be \
         read, in the in-list.",
        "e0364.ces",
        "int main() {\n    probint x = {{1, 0.5}, {2, 0.5}};\n    int total;\n    \
         probloop(x; total)\n        total = x;\n    return 0;\n}\n",
    ),
    ex(
        "E0365",
        "probloop list names something that is not a variable",
        "The in-list and out-list of a probloop (§2.9) name variables, array elements or struct \
         members, never expressions or a compound's marginal. Store the expression in a \
         variable first, or list the whole compound.",
        "e0365.ces",
        "int main() {\n    probint x = {{1, 0.5}, {2, 0.5}};\n    probint y;\n    \
         probloop(x + 1; y)\n        y = x;\n    return 0;\n}\n",
    ),
    ex(
        "E0366",
        "probabilistic condition assigns a conventional variable",
        "A statement whose condition is a distribution is an implicit probloop (§2.9, last \
         paragraph): it runs once per value of the distributions it reads, and collects the \
         distributions it assigns (docs/language.md, \"Probabilistic conditions\"). A \
         conventional variable it assigns would get a different value in each run, with no \
         single value to keep. Make the variable probabilistic, or branch on a probability: \
         `if (prob(alpha < 0.0) > 0.5)`.",
        "e0366.ces",
        "int main() {\n    probfloat alpha = UNIFORM1D(-1.0, 1.0);\n    int wrapped = 0;\n    \
         if (alpha < 0.0)\n        wrapped = 1;\n    return wrapped;\n}\n",
    ),
    ex(
        "E0367",
        "probloop body assigns a global or writes through a pointer",
        "A probloop body (§2.9) runs once per combination of its in-variables' values. A local \
         conventional variable it assigns is private to each combination, but a global or an \
         object reached through a pointer would be overwritten by the combinations in an order \
         that means nothing (docs/language.md, \"probloop\"). Assign a local variable, or \
         collect the result in a probabilistic out-variable.",
        "e0367.ces",
        "int count;\n\nint main() {\n    probint x = {{1, 0.5}, {2, 0.5}};\n    probint y;\n    \
         probloop(x; y) {\n        y = x;\n        count = count + 1;\n    }\n    return 0;\n}\n",
    ),
    Explanation {
        code: "E0368",
        title: "probabilistic condition over a whole array of distributions",
        text: "A statement with a probabilistic condition runs as an implicit probloop over every \
               distribution it reads or writes (§2.9). If it named an array of distributions as \
               a whole, cesc could not tell which elements to loop over. Write an explicit \
               probloop that lists the elements it uses.",
        example: None,
        no_example: Some(
            "the checker collects only places of probabilistic type (single distributions and \
             compounds) as the statement's reads and writes, never whole arrays, so no program \
             reaches this check today; it guards against later changes to that collection",
        ),
    },
    ex(
        "E0369",
        "condition remains probabilistic",
        "The condition of `?:` is a distribution, or a condition stays probabilistic even when \
         its statement is run once per value of the variables it names (for example it tests a \
         distribution constant such as `UNIFORM1D(0.0, 1.0) < 0.5`). There is no single branch to take. Test \
         a probability, `prob(x > 1) > 0.5 ? a : b`, or write an `if`, which is run once per \
         value (§2.9).",
        "e0369.ces",
        "int main() {\n    probint x = {{1, 0.5}, {2, 0.5}};\n    probint y;\n    \
         y = x > 1 ? 1 : 0;\n    return 0;\n}\n",
    ),
    ex(
        "E0370",
        "`return` inside a probloop body",
        "A probloop body (§2.9) runs once per combination of values; a `return` in one of them \
         would leave the function with one value and abandon the other combinations. Assign an \
         out-variable instead, and return after the probloop.",
        "e0370.ces",
        "int main() {\n    probint x = {{1, 0.5}, {2, 0.5}};\n    probint y;\n    \
         probloop(x; y) {\n        if (x > 1)\n            return 1;\n        y = x;\n    }\n    \
         return 0;\n}\n",
    ),
    // ---- CES: learning -----------------------------------------------------------------------
    ex(
        "E0380",
        "unsupported declaration of an approximator",
        "A function approximator is declared `fa name;` (or `fa name();`, §3.1). Arrays of \
         approximators, pointers to them and functions returning them are not supported: each \
         approximator's parameters are saved under its name (docs/language.md, \"Function \
         approximators\"). Declare each approximator on its own.",
        "e0380.ces",
        "fa nets[3];\n\nint main() {\n    return 0;\n}\n",
    ),
    ex(
        "E0381",
        "`faconfigure` or `faset` on something that is not an approximator",
        "The first argument of `faconfigure` and `faset` (§3.1) is an approximator declared \
         with `fa` (written `&f` or `f`). Pass the approximator, not another variable.",
        "e0381.ces",
        "int main() {\n    float net;\n    faset(&net, step_size, 0.05);\n    return 0;\n}\n",
    ),
    ex(
        "E0382",
        "invalid `faconfigure` or `faset` constant",
        "`faconfigure(&f, TYPE, in_dim, IN, out_dim, OUT, extra)` (§3.1, Table 1) needs TYPE one \
         of `NEURONET`, `RADIALBASIS`, `POLYNOMIAL`, `LINEAR`, IN and OUT one of `FLOAT`, \
         `PROBFLOAT`, `PROBINT`, `PROBCHAR`, `PROBBOOL`, and positive constant dimensions; \
         `faset`'s parameter is one of Table 1's names (`step_size`, `momentum`, ...). They \
         must be constants because cesc checks every later call against the configuration at \
         compile time. Use the named constants and literal dimensions.",
        "e0382.ces",
        "fa net;\n\nint main() {\n    int n = 3;\n    faconfigure(&net, NEURONET, n, FLOAT, 1, \
         FLOAT, 5);\n    return 0;\n}\n",
    ),
    ex(
        "E0383",
        "approximator used before `faconfigure`",
        "An approximator is called before any `faconfigure` of it in the source. cesc takes \
         the input and output types from the configuration (§3.1), so the `faconfigure` must \
         come first in the program text. Move the `faconfigure` above the first call.",
        "e0383.ces",
        "fa net;\n\nint main() {\n    float x[2], y;\n    y = net(x);\n    return 0;\n}\n",
    ),
    ex(
        "E0384",
        "approximator input or output of the wrong type",
        "The input of an approximator call must match its configuration (§3.1): a float array \
         of `in_dim` elements (or a float when `in_dim` is 1) for FLOAT inputs, a distribution \
         or a compound of `in_dim` fields for probabilistic ones. Likewise its output must be \
         stored in a variable of the output's type and dimension. Match the variable to the \
         `faconfigure` call, or change the configuration.",
        "e0384.ces",
        "fa net;\n\nint main() {\n    float x[3], y;\n    faconfigure(&net, NEURONET, 2, FLOAT, \
         1, FLOAT, 4);\n    y = net(x);\n    return 0;\n}\n",
    ),
    ex(
        "E0385",
        "training a value that is not a trainable variable",
        "The left side of `y <- target;` (§3.2) must be a variable holding a number, an array \
         of numbers, a distribution, a compound or a record of numbers: training compares what \
         it holds with the target. Train the variable the approximator's output was stored in.",
        "e0385.ces",
        "int main() {\n    int x = 0;\n    int *p = &x;\n    p <- 0;\n    return 0;\n}\n",
    ),
    ex(
        "E0386",
        "training target of another dimension",
        "`y <- target;` (§3.2, eq. 26) computes an error between `y` and the target, so they \
         need the same dimension: a number or distribution for a scalar, an array of the same \
         length for an array or compound. Make the target match.",
        "e0386.ces",
        "fa net;\n\nint main() {\n    float x[2], y[2], t[3];\n    faconfigure(&net, NEURONET, \
         2, FLOAT, 2, FLOAT, 4);\n    y = net(x);\n    y <- t;\n    return 0;\n}\n",
    ),
    ex(
        "E0387",
        "joint approximator output used inside an expression",
        "An approximator with several probabilistic outputs returns a joint distribution over \
         all of them (§3.4), which only a compound of as many fields can hold. Assign the call \
         whole, `c = f(x);`, to such a compound, and use its marginals afterwards.",
        "e0387.ces",
        "fa net;\n\nint main() {\n    float x[1];\n    probfloat p;\n    faconfigure(&net, \
         NEURONET, 1, FLOAT, 2, PROBFLOAT, 4);\n    p = net(x) # p;\n    return 0;\n}\n",
    ),
    ex(
        "E0391",
        "robot interface call with a wrong argument",
        "The robot interface builtins (docs/language.md, \"The robot interface\"; Table 4) fill \
         in arguments of fixed types: `GET_SONAR(scan)` a `float[24]`, `GET_IMAGE(image)` a \
         `float[300]`, `GET_ODOM(&o)` a struct with float fields `rotation` and `transl`, \
         `GET_TARGET(&v)` a number, `SET_VEL(trans, rot)` two numbers, `LOAD_DATA` Table 4's \
         records. Declare the variable with the expected type.",
        "e0391.ces",
        "int main() {\n    float scan[12];\n    GET_SONAR(scan);\n    return 0;\n}\n",
    ),
    ex(
        "E0392",
        "robot interface call without a variable to fill in",
        "The robot interface builtins that read sensors write their result into the variable \
         they are given (`GET_ODOM(&o)`, `GET_SONAR(scan)`), so the argument must be a variable, \
         element or member, not a computed value. Pass the variable.",
        "e0392.ces",
        "int main() {\n    float v;\n    GET_TARGET(&(v + 1.0));\n    return 0;\n}\n",
    ),
    ex(
        "W0390",
        "training step cannot change anything",
        "The variable trained with `<-` (§3.2) depends on no function approximator, or only \
         through code that stops gradients: comparisons, casts to integers, `ml`/`median`, \
         conventional `if`/`while` on floats (eq. 27), globals, struct fields and user \
         functions' arguments and results (docs/language.md, \"Which values carry \
         gradients\"). The statement compiles and does nothing. Train a value computed \
         differentiably from an approximator's output.",
        "w0390.ces",
        "int main() {\n    float y = 1.0;\n    y <- 2.0;\n    return 0;\n}\n",
    ),
    ex(
        "W0393",
        "copies of one distribution combined as independent",
        "After `y = x;` the variables `x` and `y` hold the same distribution, but CES treats \
         different variables as independent (§2.7, eqs. 13–14): `z = x - y;` combines every \
         value of `x` with every value of `y`, while `z = x - x;` is the Dirac at 0. If you meant \
         the values to stay equal, use one variable in the statement, enumerate it in a \
         probloop (`probloop(x; z) z = x - x;`), or keep both in a compound so that they stay \
         dependent. If independence is what you meant, the program is fine: this is a \
         warning.",
        "w0393.ces",
        "int main() {\n    probint x = {{1, 0.5}, {2, 0.5}};\n    probint y, z;\n    y = x;\n    \
         z = x - y;\n    return 0;\n}\n",
    ),
];
