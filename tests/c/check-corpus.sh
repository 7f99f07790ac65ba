#!/bin/sh
# Check the C differential-test corpus against gcc.
#
# run/*.c:  each program must compile with
#             gcc -std=c99 -Wall -Wextra -O0 -fsanitize=undefined,address -fno-sanitize-recover=all
#           (K&R programs, which use an implicit-int `main()`, are also compiled and run
#           with -std=gnu89), must print something, must run
#           cleanly under the sanitizers, and its stdout + exit status must be identical
#           to a -O2 build without sanitizers.
# diagnostics/*.c: each must be rejected by gcc -std=c99 -pedantic-errors (some of the errors,
#           e.g. implicit function declarations, are only warnings in gcc 12 by default), except *_unsupported_*.c, which gcc accepts
#           (they exercise features cesc refuses).
#
# Usage: tests/c/check-corpus.sh [file.c ...]     (default: the whole corpus)
# Exit status: 0 if every check passes.

CC=${CC:-gcc}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

fail=0
nrun=0
ndiag=0
SAN="-fsanitize=undefined,address -fno-sanitize-recover=all"
# Warnings are allowed (several programs deliberately compare signed with unsigned, fall
# through switch cases, rely on dangling else, truncate in snprintf or use implicit int),
# but warnings that point at real bugs in a test program are errors:
WERR="-Werror=uninitialized -Werror=maybe-uninitialized -Werror=sequence-point
 -Werror=return-type -Werror=implicit-function-declaration -Werror=format
 -Werror=array-bounds -Werror=overflow -Werror=div-by-zero -Werror=shift-count-overflow
 -Werror=shift-negative-value -Werror=int-conversion -Werror=incompatible-pointer-types
 -Werror=unused-variable -Werror=unused-but-set-variable -Werror=unused-function
 -Werror=stringop-overflow -Werror=restrict -Werror=free-nonheap-object -Wno-error=format-truncation"

bad() { echo "FAIL $1: $2"; fail=$((fail + 1)); }

check_run() {
    f=$1
    name=$(basename "$f" .c)
    knr=0
    if grep -q '^main *(' "$f"; then knr=1; fi
    if ! $CC -std=c99 -Wall -Wextra $WERR -O0 $SAN -o "$tmp/$name.san" "$f" -lm 2>"$tmp/$name.cc"; then
        bad "$f" "does not compile cleanly with -std=c99 (sanitizers)"; cat "$tmp/$name.cc"; return
    fi
    if [ $knr = 1 ]; then
        if ! $CC -std=gnu89 -Wall -Wextra $WERR -Wno-error=return-type -O0 -o "$tmp/$name.89" "$f" -lm 2>"$tmp/$name.cc89"; then
            bad "$f" "does not compile with -std=gnu89"; cat "$tmp/$name.cc89"; return
        fi
    fi
    if ! $CC -std=c99 -w -O2 -o "$tmp/$name.o2" "$f" -lm 2>"$tmp/$name.cco2"; then
        bad "$f" "does not compile with -O2"; cat "$tmp/$name.cco2"; return
    fi
    "$tmp/$name.san" >"$tmp/$name.out1" 2>"$tmp/$name.err1" </dev/null
    rc1=$?
    "$tmp/$name.o2" >"$tmp/$name.out2" 2>"$tmp/$name.err2" </dev/null
    rc2=$?
    if grep -q -e 'runtime error' -e 'Sanitizer' "$tmp/$name.err1"; then
        bad "$f" "sanitizer report"; head -20 "$tmp/$name.err1"; return
    fi
    if [ $rc1 != $rc2 ]; then
        bad "$f" "exit status differs: sanitized $rc1, -O2 $rc2"; return
    fi
    if ! cmp -s "$tmp/$name.out1" "$tmp/$name.out2"; then
        bad "$f" "stdout differs between sanitized -O0 and -O2"
        diff "$tmp/$name.out1" "$tmp/$name.out2" | head -20; return
    fi
    if [ $knr = 1 ]; then
        "$tmp/$name.89" >"$tmp/$name.out3" 2>/dev/null </dev/null
        rc3=$?
        if [ $rc3 != $rc1 ] || ! cmp -s "$tmp/$name.out1" "$tmp/$name.out3"; then
            bad "$f" "gnu89 build behaves differently"; return
        fi
    fi
    if [ ! -s "$tmp/$name.out1" ]; then
        bad "$f" "prints nothing"; return
    fi
    first=$(head -n 1 "$f")
    case $first in
        "/*"*"*/") ;;
        *) bad "$f" "first line is not a /* ... */ comment" ; return ;;
    esac
    lines=$(wc -l <"$f")
    if [ "$lines" -lt 20 ] || [ "$lines" -gt 120 ]; then
        bad "$f" "has $lines lines (want 20-120)"; return
    fi
    [ -n "$VERBOSE" ] && [ -s "$tmp/$name.cc" ] && grep 'warning:' "$tmp/$name.cc"
    nrun=$((nrun + 1))
    [ -n "$VERBOSE" ] && echo "ok   $f (exit $rc1)"
}

check_diag() {
    f=$1
    case $(basename "$f") in
        *_unsupported_*)
            if ! $CC -std=c99 -fsyntax-only -w "$f" 2>"$tmp/diag.err"; then
                bad "$f" "unsupported-feature file should be valid C"; cat "$tmp/diag.err"; return
            fi ;;
        *)
            if $CC -std=c99 -pedantic-errors -fsyntax-only "$f" >/dev/null 2>"$tmp/diag.err"; then
                bad "$f" "gcc accepts it"; return
            fi
            [ -n "$VERBOSE" ] && { echo "ok   $f:"; grep -m1 -E 'error' "$tmp/diag.err"; } ;;
    esac
    ndiag=$((ndiag + 1))
}

if [ $# = 0 ]; then
    set -- "$here"/run/*.c "$here"/diagnostics/*.c
fi
for f in "$@"; do
    case $f in
        *diagnostics/*) check_diag "$f" ;;
        *) check_run "$f" ;;
    esac
done
echo "run programs ok: $nrun, diagnostics ok: $ndiag, failures: $fail"
[ $fail = 0 ]
