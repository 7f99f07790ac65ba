//! Plane geometry for the simulator: points, wall segments, ray casts. Units are centimetres and
//! radians, angles counter-clockwise from the +x axis.

use std::f64::consts::PI;
use std::ops::{Add, Mul, Sub};

/// A point or direction in the corridor plane (cm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vec2 {
    pub x: f64,
    pub y: f64,
}

impl Vec2 {
    pub const fn new(x: f64, y: f64) -> Self {
        Vec2 { x, y }
    }

    /// The unit vector at `angle` radians.
    pub fn unit(angle: f64) -> Self {
        Vec2::new(angle.cos(), angle.sin())
    }

    pub fn dot(self, o: Vec2) -> f64 {
        self.x * o.x + self.y * o.y
    }

    /// The z component of the 3-D cross product: positive when `o` is counter-clockwise of self.
    pub fn cross(self, o: Vec2) -> f64 {
        self.x * o.y - self.y * o.x
    }

    pub fn norm(self) -> f64 {
        self.dot(self).sqrt()
    }
}

impl Add for Vec2 {
    type Output = Vec2;
    fn add(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x + o.x, self.y + o.y)
    }
}

impl Sub for Vec2 {
    type Output = Vec2;
    fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x - o.x, self.y - o.y)
    }
}

impl Mul<f64> for Vec2 {
    type Output = Vec2;
    fn mul(self, k: f64) -> Vec2 {
        Vec2::new(self.x * k, self.y * k)
    }
}

/// A wall: a straight segment from `a` to `b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub a: Vec2,
    pub b: Vec2,
}

/// Where a ray first meets something: distance along the ray and the cosine of the angle
/// between the ray and the surface normal (1 = head-on, 0 = grazing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    pub distance: f64,
    pub cos_incidence: f64,
}

impl Segment {
    pub const fn new(a: Vec2, b: Vec2) -> Self {
        Segment { a, b }
    }

    /// The first intersection of the ray `origin + t * dir` (`dir` a unit vector, `t > 0`) with
    /// the segment.
    pub fn ray_hit(&self, origin: Vec2, dir: Vec2) -> Option<Hit> {
        let e = self.b - self.a;
        let denom = dir.cross(e);
        // A ray parallel to the wall never sees it (and would divide by zero).
        if denom.abs() < 1e-12 {
            return None;
        }
        let w = self.a - origin;
        let t = w.cross(e) / denom;
        let s = w.cross(dir) / denom;
        if t <= 1e-9 || !(0.0..=1.0).contains(&s) {
            return None;
        }
        Some(Hit {
            distance: t,
            cos_incidence: (denom / e.norm()).abs(),
        })
    }

    /// The distance from `p` to the nearest point of the segment.
    pub fn distance_to(&self, p: Vec2) -> f64 {
        let e = self.b - self.a;
        let len2 = e.dot(e);
        let t = if len2 == 0.0 {
            0.0
        } else {
            ((p - self.a).dot(e) / len2).clamp(0.0, 1.0)
        };
        (p - (self.a + e * t)).norm()
    }
}

/// The first intersection of the ray `origin + t * dir` with a circle; 0 when the origin is
/// inside it (a sensor pressed against a person reads its minimum).
pub fn ray_circle(origin: Vec2, dir: Vec2, centre: Vec2, radius: f64) -> Option<f64> {
    let oc = origin - centre;
    let b = oc.dot(dir);
    let c = oc.dot(oc) - radius * radius;
    let disc = b * b - c;
    if disc < 0.0 {
        return None;
    }
    let root = disc.sqrt();
    let near = -b - root;
    let far = -b + root;
    if far <= 0.0 {
        None
    } else {
        Some(near.max(0.0))
    }
}

/// `angle` wrapped into (-π, π].
pub fn wrap_angle(angle: f64) -> f64 {
    let a = angle.rem_euclid(2.0 * PI);
    if a > PI {
        a - 2.0 * PI
    } else {
        a
    }
}
