//! `<math.h>`: the double functions and their `float` twins (`f` suffix).
//!
//! Rust's float methods lower to the platform libm, so results match C's. Only the names and
//! C-specific semantics (`fmod`, `round`) need mapping.

/// Defines `$name(x) -> $t` as a call of the `$t` method `$method`.
macro_rules! unary {
    ($($name:ident, $fname:ident => $method:ident;)*) => {
        $(
            #[inline]
            pub fn $name(x: f64) -> f64 {
                x.$method()
            }

            #[inline]
            pub fn $fname(x: f32) -> f32 {
                x.$method()
            }
        )*
    };
}

/// Defines `$name(x, y) -> $t` as a call of the `$t` method `$method`.
macro_rules! binary {
    ($($name:ident, $fname:ident => $method:ident;)*) => {
        $(
            #[inline]
            pub fn $name(x: f64, y: f64) -> f64 {
                x.$method(y)
            }

            #[inline]
            pub fn $fname(x: f32, y: f32) -> f32 {
                x.$method(y)
            }
        )*
    };
}

unary! {
    sin, sinf => sin;
    cos, cosf => cos;
    tan, tanf => tan;
    asin, asinf => asin;
    acos, acosf => acos;
    atan, atanf => atan;
    sinh, sinhf => sinh;
    cosh, coshf => cosh;
    tanh, tanhf => tanh;
    exp, expf => exp;
    log, logf => ln;
    log10, log10f => log10;
    log2, log2f => log2;
    sqrt, sqrtf => sqrt;
    fabs, fabsf => abs;
    floor, floorf => floor;
    ceil, ceilf => ceil;
    // Rust's `round` rounds half away from zero, like C's.
    round, roundf => round;
    trunc, truncf => trunc;
    cbrt, cbrtf => cbrt;
}

binary! {
    atan2, atan2f => atan2;
    pow, powf => powf;
    hypot, hypotf => hypot;
    // Like C's fmin/fmax, Rust's min/max return the other operand when one is NaN.
    fmin, fminf => min;
    fmax, fmaxf => max;
}

/// C's `fmod` is the remainder truncated toward zero, which is Rust's `%` on floats.
#[inline]
pub fn fmod(x: f64, y: f64) -> f64 {
    x % y
}

#[inline]
pub fn fmodf(x: f32, y: f32) -> f32 {
    x % y
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn c_specific_semantics() {
        assert_eq!(fmod(7.5, 2.0), 1.5);
        assert_eq!(fmod(-7.5, 2.0), -1.5);
        assert_eq!(fmodf(-7.5, 2.0), -1.5);
        assert_eq!(round(2.5), 3.0);
        assert_eq!(round(-2.5), -3.0);
        assert_eq!(roundf(0.5), 1.0);
        assert_eq!(trunc(-2.7), -2.0);
        assert_eq!(fmin(f64::NAN, 1.0), 1.0);
        assert_eq!(fmaxf(2.0, f32::NAN), 2.0);
        assert!(sqrt(-1.0).is_nan());
        assert_eq!(fabs(-0.0).to_bits(), 0.0f64.to_bits());
    }

    #[test]
    fn values() {
        assert_eq!(sqrt(16.0), 4.0);
        assert_eq!(sqrtf(2.25), 1.5);
        assert_eq!(pow(2.0, 10.0), 1024.0);
        assert_eq!(powf(3.0, 2.0), 9.0);
        assert_eq!(log(1.0), 0.0);
        assert_eq!(log10(1000.0), 3.0);
        assert_eq!(log2f(8.0), 3.0);
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(floor(-1.5), -2.0);
        assert_eq!(ceilf(1.2), 2.0);
        assert_eq!(hypot(3.0, 4.0), 5.0);
        assert_eq!(cbrt(27.0), 3.0);
        assert!((sin(core::f64::consts::FRAC_PI_2) - 1.0).abs() < 1e-15);
        assert!((cosf(0.0) - 1.0).abs() < 1e-7);
        assert!((atan2(1.0, 1.0) - core::f64::consts::FRAC_PI_4).abs() < 1e-15);
        assert!((tan(0.5) - 0.5f64.tan()).abs() < 1e-15);
        assert_eq!(
            asin(0.0) + acos(1.0) + atan(0.0) + sinh(0.0) + tanh(0.0),
            0.0
        );
        assert_eq!(cosh(0.0), 1.0);
    }
}
