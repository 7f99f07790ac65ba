//! The sonar ring. Each beam is a cone of rays cast from the robot's rim; a ray echoes off a
//! person always (clothes scatter), off a wall only if it meets it within `specular_deg` of
//! the wall's normal, and a steeper ray is reflected away and sees nothing behind that wall. The
//! reading is the nearest echo with Gaussian noise; a beam that hit something but got no echo is
//! a specular reflection and reads the maximum range or a spurious far value.

use super::geom::{ray_circle, Segment, Vec2};
use super::world::SonarSpec;
use super::{Pose, SONAR_COUNT};
use rand::Rng;
use rand_distr::StandardNormal;

/// A round obstacle: a person.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Circle {
    pub centre: Vec2,
    pub radius: f64,
}

/// The 24 readings (cm) for a robot of radius `robot_radius` at `pose`.
pub(crate) fn scan(
    spec: &SonarSpec,
    walls: &[Segment],
    people: &[Circle],
    pose: Pose,
    robot_radius: f64,
    rng: &mut impl Rng,
) -> [f32; SONAR_COUNT] {
    let centre = Vec2::new(pose.x, pose.y);
    let cone = spec.cone_deg.to_radians();
    let cos_specular = spec.specular_deg.to_radians().cos();
    let mut readings = [0.0f32; SONAR_COUNT];
    for (i, reading) in readings.iter_mut().enumerate() {
        // Clockwise numbering: Table 3's `i = theta / M_PI * 12` then picks the sonar that
        // points along +x, whatever the heading.
        let axis = pose.theta - (spec.offset_deg + 15.0 * i as f64).to_radians();
        let sensor = centre + Vec2::unit(axis) * robot_radius;
        let mut echo: Option<f64> = None;
        let mut hit_in_range = false;
        for k in 0..spec.rays {
            let offset = if spec.rays == 1 {
                0.0
            } else {
                (f64::from(k) / f64::from(spec.rays - 1) - 0.5) * cone
            };
            let dir = Vec2::unit(axis + offset);
            let Some((distance, echoes)) = first_hit(walls, people, sensor, dir, cos_specular)
            else {
                continue;
            };
            if distance <= spec.max_range_cm {
                hit_in_range = true;
                if echoes {
                    echo = Some(echo.map_or(distance, |e| e.min(distance)));
                }
            }
        }
        let value = match echo {
            Some(d) => {
                let sd = spec.noise_sd_cm + spec.noise_rel * d;
                d + sd * rng.sample::<f64, _>(StandardNormal)
            }
            None if hit_in_range => {
                if rng.random_bool(spec.specular_max_prob) {
                    spec.max_range_cm
                } else {
                    rng.random_range(spec.far_cm[0]..=spec.far_cm[1])
                }
            }
            None => spec.max_range_cm,
        };
        let value = if rng.random_bool(spec.dropout_prob) {
            spec.max_range_cm
        } else {
            value
        };
        *reading = value.clamp(spec.min_range_cm, spec.max_range_cm) as f32;
    }
    readings
}

/// The nearest thing the ray meets, and whether it sends an echo back.
fn first_hit(
    walls: &[Segment],
    people: &[Circle],
    origin: Vec2,
    dir: Vec2,
    cos_specular: f64,
) -> Option<(f64, bool)> {
    let wall = walls
        .iter()
        .filter_map(|w| w.ray_hit(origin, dir))
        .min_by(|a, b| a.distance.total_cmp(&b.distance))
        .map(|h| (h.distance, h.cos_incidence >= cos_specular));
    let person = people
        .iter()
        .filter_map(|p| ray_circle(origin, dir, p.centre, p.radius))
        .min_by(f64::total_cmp)
        .map(|d| (d, true));
    match (wall, person) {
        (Some(w), Some(p)) => Some(if p.0 <= w.0 { p } else { w }),
        (w, p) => w.or(p),
    }
}
