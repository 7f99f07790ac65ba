//! `<ctype.h>`: character classification and case mapping in the "C" locale.
//!
//! Arguments are `int`s holding an `unsigned char` value or `EOF`; anything outside
//! `0..=255` (including negative `char`s, which are undefined in C) classifies as nothing.

/// The argument as a byte, if it is a valid `unsigned char` value.
#[inline]
fn byte(c: i32) -> Option<u8> {
    u8::try_from(c).ok()
}

#[inline]
fn test(c: i32, class: fn(&u8) -> bool) -> i32 {
    i32::from(byte(c).is_some_and(|b| class(&b)))
}

#[inline]
pub fn isdigit(c: i32) -> i32 {
    test(c, u8::is_ascii_digit)
}

#[inline]
pub fn isalpha(c: i32) -> i32 {
    test(c, u8::is_ascii_alphabetic)
}

#[inline]
pub fn isalnum(c: i32) -> i32 {
    test(c, u8::is_ascii_alphanumeric)
}

/// Space, `\t`, `\n`, `\v`, `\f` and `\r` (Rust's `is_ascii_whitespace` omits `\v`).
#[inline]
pub fn isspace(c: i32) -> i32 {
    test(c, |b| matches!(b, b' ' | b'\t'..=b'\r'))
}

#[inline]
pub fn isupper(c: i32) -> i32 {
    test(c, u8::is_ascii_uppercase)
}

#[inline]
pub fn islower(c: i32) -> i32 {
    test(c, u8::is_ascii_lowercase)
}

#[inline]
pub fn isprint(c: i32) -> i32 {
    test(c, |b| (b' '..=b'~').contains(b))
}

#[inline]
pub fn ispunct(c: i32) -> i32 {
    test(c, u8::is_ascii_punctuation)
}

#[inline]
pub fn isxdigit(c: i32) -> i32 {
    test(c, u8::is_ascii_hexdigit)
}

#[inline]
pub fn toupper(c: i32) -> i32 {
    byte(c).map_or(c, |b| i32::from(b.to_ascii_uppercase()))
}

#[inline]
pub fn tolower(c: i32) -> i32 {
    byte(c).map_or(c, |b| i32::from(b.to_ascii_lowercase()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The members of a class among all `unsigned char` values, as a string.
    fn members(class: fn(i32) -> i32) -> String {
        (0..=255u8)
            .filter(|&b| class(i32::from(b)) != 0)
            .map(char::from)
            .collect()
    }

    #[test]
    fn classes_match_c_locale() {
        assert_eq!(members(isdigit), "0123456789");
        assert_eq!(members(isxdigit), "0123456789ABCDEFabcdef");
        assert_eq!(members(isspace), "\t\n\u{b}\u{c}\r ");
        assert_eq!(members(isupper), "ABCDEFGHIJKLMNOPQRSTUVWXYZ");
        assert_eq!(members(islower), "abcdefghijklmnopqrstuvwxyz");
        assert_eq!(members(isalpha).len(), 52);
        assert_eq!(members(isalnum).len(), 62);
        assert_eq!(members(ispunct), "!\"#$%&'()*+,-./:;<=>?@[\\]^_`{|}~");
        assert_eq!(members(isprint).len(), 95);
        for class in [isdigit, isalpha, isspace, isprint, ispunct] {
            assert_eq!(class(-1), 0, "EOF is in no class");
            assert_eq!(class(0x1_00 + i32::from(b'a')), 0);
        }
    }

    #[test]
    fn case_mapping() {
        assert_eq!(toupper(i32::from(b'a')), i32::from(b'A'));
        assert_eq!(toupper(i32::from(b'A')), i32::from(b'A'));
        assert_eq!(tolower(i32::from(b'Z')), i32::from(b'z'));
        assert_eq!(tolower(i32::from(b'1')), i32::from(b'1'));
        assert_eq!(toupper(-1), -1);
        assert_eq!(
            tolower(0xC9),
            0xC9,
            "no letters beyond ASCII in the C locale"
        );
    }
}
