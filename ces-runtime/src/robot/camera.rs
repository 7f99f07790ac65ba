//! The camera: a pinhole camera tilted up by `tilt_deg`, whose picture is sub-sampled to
//! 10 × 10 RGB. It sees people as flat frontal figures (legs, torso, head, two arms with hands)
//! in perspective, in front of the corridor when the world describes its scenery (walls with
//! doors and niches, end walls, floor, a ceiling with lights), else in front of wall above the
//! horizon and floor below. The carrier raises an arm to gesture; since he faces the robot,
//! his left hand appears on the image's right. Lighting (brightness,
//! colour cast, a left-right slope, flicker) and pixel noise vary as the world file says.

use super::geom::{Segment, Vec2};
use super::world::{CameraSpec, CarrierSpec, Gesture, Range, Rgb, SceneSpec, World};
use super::{Pose, IMAGE_HEIGHT, IMAGE_LEN, IMAGE_WIDTH};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

/// The light of one stretch of the day.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Lighting {
    brightness: f64,
    tint: Rgb,
    gradient: f64,
}

impl Lighting {
    pub fn draw(spec: &CameraSpec, rng: &mut impl Rng) -> Lighting {
        let brightness = uniform(rng, spec.brightness);
        let tint = [0; 3].map(|_| 1.0 + spec.tint_sd * normal(rng));
        Lighting {
            brightness,
            tint,
            gradient: uniform(rng, spec.gradient),
        }
    }
}

/// What a person wears and how tall they are.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Appearance {
    pub shirt: Rgb,
    pub trousers: Rgb,
    pub skin: Rgb,
    pub height: f64,
}

impl Appearance {
    pub fn draw(
        shirts: &[Rgb],
        trousers: &[Rgb],
        skin: &[Rgb],
        jitter: f64,
        height: Range,
        rng: &mut impl Rng,
    ) -> Appearance {
        let mut pick = |palette: &[Rgb]| {
            let base = palette[rng.random_range(0..palette.len())];
            base.map(|c| (c + jitter * normal(rng)).clamp(0.0, 1.0))
        };
        Appearance {
            shirt: pick(shirts),
            trousers: pick(trousers),
            skin: pick(skin),
            height: uniform(rng, height),
        }
    }
}

/// A person in front of the camera: `depth` cm ahead, `lateral` cm to the left, arm angles in
/// degrees above the horizontal (his left arm, his right arm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Figure {
    pub depth: f64,
    pub lateral: f64,
    pub look: Appearance,
    pub left_arm_deg: f64,
    pub right_arm_deg: f64,
}

/// One visit of the carrier: how he looks and holds his arms this time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Visit {
    pub look: Appearance,
    pub gesture: Gesture,
    raised_deg: [f64; 2],
    lowered_deg: [f64; 2],
}

impl Visit {
    pub fn draw(spec: &CarrierSpec, gesture: Gesture, rng: &mut impl Rng) -> Visit {
        let look = Appearance::draw(
            &spec.shirts,
            &spec.trousers,
            &spec.skin,
            spec.colour_jitter,
            spec.height_scale,
            rng,
        );
        Visit {
            look,
            gesture,
            raised_deg: [0; 2].map(|_| uniform(rng, spec.raised_arm_deg)),
            lowered_deg: [0; 2].map(|_| uniform(rng, spec.lowered_arm_deg)),
        }
    }

    /// This frame's (left, right) arm angles: the visit's pose with jitter, and now and then a
    /// hanging arm half raised, which is still no gesture.
    pub fn arms(&self, spec: &CarrierSpec, rng: &mut impl Rng) -> (f64, f64) {
        let raised = [self.gesture.left(), self.gesture.right()];
        let mut angle = [0.0; 2];
        for side in 0..2 {
            let base = if raised[side] {
                self.raised_deg[side]
            } else if rng.random_bool(spec.ambiguous_prob) {
                uniform(rng, spec.ambiguous_arm_deg)
            } else {
                self.lowered_deg[side]
            };
            angle[side] = base + spec.arm_jitter_deg * normal(rng);
        }
        (angle[0], angle[1])
    }
}

/// The corridor's surfaces, for drawing what the camera sees behind the people.
#[derive(Debug, Clone)]
pub(crate) struct Scenery {
    spec: SceneSpec,
    wall_rgb: Rgb,
    floor_rgb: Rgb,
    width: f64,
    surfaces: Vec<(Segment, Surface)>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Surface {
    /// Along the corridor, lit as `wall_rgb`.
    LongWall,
    /// Facing along the corridor: shaded by `cross_wall_shade`.
    CrossWall,
    /// The back of a recess, holding a door.
    Door,
}

impl Scenery {
    /// The scenery of `world`, if its camera has any.
    pub fn new(world: &World) -> Option<Scenery> {
        let spec = world.camera.scenery.clone()?;
        let width = world.corridor.width_cm;
        let surfaces = world
            .geometry()
            .walls
            .into_iter()
            .map(|wall| {
                let surface = if wall.a.x != wall.b.x {
                    Surface::CrossWall
                } else if (0.0..=width).contains(&wall.a.x) {
                    Surface::LongWall
                } else {
                    Surface::Door
                };
                (wall, surface)
            })
            .collect();
        Some(Scenery {
            spec,
            wall_rgb: world.camera.wall_rgb,
            floor_rgb: world.camera.floor_rgb,
            width,
            surfaces,
        })
    }

    /// What the camera at `eye`, `height` cm above the floor, sees along the horizontal unit
    /// direction `dir`, the ray rising `rise` cm per cm of horizontal distance.
    fn colour(&self, eye: Vec2, height: f64, dir: Vec2, rise: f64) -> Rgb {
        let nearest = self
            .surfaces
            .iter()
            .filter_map(|(wall, surface)| Some((wall.ray_hit(eye, dir)?.distance, *surface)))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let spec = &self.spec;
        if let Some((distance, surface)) = nearest {
            let z = height + rise * distance;
            if (0.0..=spec.ceiling_cm).contains(&z) {
                return match surface {
                    Surface::LongWall => self.wall_rgb,
                    Surface::CrossWall => self.wall_rgb.map(|c| c * spec.cross_wall_shade),
                    Surface::Door if z < spec.door_height_cm => spec.door_rgb,
                    Surface::Door => self.wall_rgb,
                };
            }
        }
        if rise <= 0.0 {
            return self.floor_rgb;
        }
        let above = eye + dir * ((spec.ceiling_cm - height) / rise);
        let half = spec.light_size_cm / 2.0;
        let along = (above.y - spec.light_spacing_cm / 2.0).rem_euclid(spec.light_spacing_cm);
        let under_light = (above.x - self.width / 2.0).abs() <= half
            && along.min(spec.light_spacing_cm - along) <= half;
        if under_light {
            spec.light_rgb
        } else {
            spec.ceiling_rgb
        }
    }
}

/// What the camera sees where no figure is.
#[derive(Clone, Copy)]
pub(crate) enum Backdrop<'a> {
    /// `wall_rgb` above the horizon, `floor_rgb` below it.
    Plain,
    /// The corridor, seen from `eye` facing `forward` (unit vectors, `left` 90° from it).
    Corridor {
        scenery: &'a Scenery,
        eye: Vec2,
        forward: Vec2,
        left: Vec2,
    },
}

impl<'a> Backdrop<'a> {
    /// The corridor from `pose` if there is scenery, else the plain backdrop.
    pub fn at(scenery: Option<&'a Scenery>, pose: Pose) -> Backdrop<'a> {
        scenery.map_or(Backdrop::Plain, |scenery| Backdrop::Corridor {
            scenery,
            eye: Vec2::new(pose.x, pose.y),
            forward: Vec2::unit(pose.theta),
            left: Vec2::unit(pose.theta + std::f64::consts::FRAC_PI_2),
        })
    }

    fn colour(&self, spec: &CameraSpec, ray: &Ray) -> Rgb {
        match self {
            Backdrop::Plain if ray.up > 0.0 => spec.wall_rgb,
            Backdrop::Plain => spec.floor_rgb,
            Backdrop::Corridor {
                scenery,
                eye,
                forward,
                left,
            } => {
                let horizontal = *forward * ray.ahead + *left * ray.left;
                let run = horizontal.norm().max(1e-9);
                scenery.colour(*eye, spec.height_cm, horizontal * (1.0 / run), ray.up / run)
            }
        }
    }
}

/// Whether a figure at this position is in the picture (for the gesture labels).
pub(crate) fn in_view(spec: &CameraSpec, depth: f64, lateral: f64) -> bool {
    depth > MIN_DEPTH_CM
        && depth <= spec.max_range_cm
        && lateral.atan2(depth).abs() <= spec.fov_deg.to_radians() / 2.0
}

/// Figures closer than this would fill the picture with one pixel of a shirt; not drawn.
const MIN_DEPTH_CM: f64 = 20.0;
/// Sub-samples per pixel side, for anti-aliased edges (a hand is about one pixel).
const SUPERSAMPLE: usize = 3;

/// Renders the picture.
pub(crate) fn render(
    spec: &CameraSpec,
    light: &Lighting,
    figures: &[Figure],
    backdrop: Backdrop,
    rng: &mut impl Rng,
) -> [f32; IMAGE_LEN] {
    let half_tan = (spec.fov_deg.to_radians() / 2.0).tan();
    let (tilt_sin, tilt_cos) = spec.tilt_deg.to_radians().sin_cos();
    let mut near_first: Vec<&Figure> = figures
        .iter()
        .filter(|f| f.depth > MIN_DEPTH_CM && f.depth <= spec.max_range_cm)
        .collect();
    near_first.sort_by(|a, b| a.depth.total_cmp(&b.depth));
    let flicker = 1.0 + spec.flicker_sd * normal(rng);
    let (half_w, half_h) = (IMAGE_WIDTH as f64 / 2.0, IMAGE_HEIGHT as f64 / 2.0);
    let mut raw = [0.0f64; IMAGE_LEN];
    for row in 0..IMAGE_HEIGHT {
        for col in 0..IMAGE_WIDTH {
            let mut sum = [0.0; 3];
            for sr in 0..SUPERSAMPLE {
                for sc in 0..SUPERSAMPLE {
                    let u = col as f64 + (sc as f64 + 0.5) / SUPERSAMPLE as f64;
                    let v = row as f64 + (sr as f64 + 0.5) / SUPERSAMPLE as f64;
                    // The viewing ray through (u, v) in (ahead, left, up) components, the
                    // camera tilted up by `tilt_deg`.
                    let left = (half_w - u) / half_w * half_tan;
                    let up_in_camera = (half_h - v) / half_h * half_tan;
                    let ray = Ray {
                        ahead: tilt_cos - up_in_camera * tilt_sin,
                        left,
                        up: tilt_sin + up_in_camera * tilt_cos,
                    };
                    let colour = near_first
                        .iter()
                        .find_map(|f| figure_colour(f, &ray, spec.height_cm))
                        .unwrap_or_else(|| backdrop.colour(spec, &ray));
                    for ch in 0..3 {
                        sum[ch] += colour[ch];
                    }
                }
            }
            let slope = light.gradient * (col as f64 + 0.5 - half_w) / half_w;
            let light_here = light.brightness * flicker * (1.0 + slope);
            for ch in 0..3 {
                let mean = sum[ch] / (SUPERSAMPLE * SUPERSAMPLE) as f64;
                raw[(row * IMAGE_WIDTH + col) * 3 + ch] =
                    mean * light_here * light.tint[ch] + spec.pixel_noise_sd * normal(rng);
            }
        }
    }
    let gain = if spec.auto_white_balance {
        [0, 1, 2].map(|ch| {
            let sum: f64 = raw.iter().skip(ch).step_by(3).sum();
            let mean = sum / (IMAGE_LEN / 3) as f64;
            if mean > 0.0 {
                GREY / mean
            } else {
                1.0
            }
        })
    } else {
        [1.0; 3]
    };
    let mut image = [0.0f32; IMAGE_LEN];
    for (i, (out, v)) in image.iter_mut().zip(raw).enumerate() {
        *out = (v * gain[i % 3]).clamp(0.0, 1.0) as f32;
    }
    image
}

/// The mean a white-balanced picture's channels are scaled to.
const GREY: f64 = 0.5;

struct Ray {
    ahead: f64,
    left: f64,
    up: f64,
}

/// The colour of figure `f` where `ray` meets the plane it stands in, if it covers that point.
/// Body measurements are those of a 175 cm person, in cm from the floor (z) and from the body's
/// midline (x, towards the image's right).
fn figure_colour(f: &Figure, ray: &Ray, camera_height: f64) -> Option<Rgb> {
    if ray.ahead <= 0.0 {
        return None;
    }
    let t = f.depth / ray.ahead;
    let s = f.look.height;
    let x = (f.lateral - t * ray.left) / s;
    let z = (camera_height + t * ray.up) / s;
    // His left arm is on the image's right because he faces the camera.
    for (side, angle) in [(1.0, f.left_arm_deg), (-1.0, f.right_arm_deg)] {
        let a = angle.to_radians();
        let dir = (side * a.cos(), a.sin());
        let shoulder = (side * 20.0, 143.0);
        let arm_end = (shoulder.0 + 62.0 * dir.0, shoulder.1 + 62.0 * dir.1);
        let hand = (arm_end.0 + 7.0 * dir.0, arm_end.1 + 7.0 * dir.1);
        if dist2(x, z, hand) <= 8.0 * 8.0 {
            return Some(f.look.skin);
        }
        if dist_to_segment(x, z, shoulder, arm_end) <= 7.0 {
            return Some(f.look.shirt);
        }
    }
    if dist2(x, z, (0.0, 163.0)) <= 11.0 * 11.0 {
        return Some(f.look.skin);
    }
    if x.abs() <= 20.0 && (90.0..=148.0).contains(&z) {
        return Some(f.look.shirt);
    }
    if x.abs() <= 17.0 && (0.0..90.0).contains(&z) {
        return Some(f.look.trousers);
    }
    None
}

fn dist2(x: f64, z: f64, p: (f64, f64)) -> f64 {
    (x - p.0).powi(2) + (z - p.1).powi(2)
}

fn dist_to_segment(x: f64, z: f64, a: (f64, f64), b: (f64, f64)) -> f64 {
    let (ex, ez) = (b.0 - a.0, b.1 - a.1);
    let t = (((x - a.0) * ex + (z - a.1) * ez) / (ex * ex + ez * ez)).clamp(0.0, 1.0);
    dist2(x, z, (a.0 + t * ex, a.1 + t * ez)).sqrt()
}

/// One picture of the carrier as the waiting robot sees him, with its gesture.
#[derive(Debug, Clone, PartialEq)]
pub struct GestureSample {
    pub image: [f32; IMAGE_LEN],
    pub gesture: Gesture,
}

/// `n` pictures of the carrier showing the four gestures in turn, each with its own clothes,
/// lighting, position and arm pose drawn from `world`'s distributions, and no one else in view,
/// the robot standing at home: a gesture data set (a world file with other clothes and
/// lighting gives an independent test set, as the paper's second day did).
pub fn gesture_samples(world: &World, seed: u64, n: usize) -> Vec<GestureSample> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let carrier = &world.carrier;
    let scenery = Scenery::new(world);
    let home = &world.locations.home;
    let backdrop = Backdrop::at(
        scenery.as_ref(),
        Pose {
            x: home.x_cm,
            y: home.y_cm,
            theta: home.heading_deg.to_radians(),
        },
    );
    (0..n)
        .map(|i| {
            let gesture = Gesture::ALL[i % Gesture::ALL.len()];
            let visit = Visit::draw(carrier, gesture, &mut rng);
            let light = Lighting::draw(&world.camera, &mut rng);
            let (left_arm_deg, right_arm_deg) = visit.arms(carrier, &mut rng);
            let figure = Figure {
                depth: uniform(&mut rng, carrier.distance_cm),
                lateral: uniform(&mut rng, carrier.lateral_cm),
                look: visit.look,
                left_arm_deg,
                right_arm_deg,
            };
            GestureSample {
                image: render(&world.camera, &light, &[figure], backdrop, &mut rng),
                gesture,
            }
        })
        .collect()
}

pub(crate) fn uniform(rng: &mut impl Rng, r: Range) -> f64 {
    if r[0] == r[1] {
        r[0]
    } else {
        rng.random_range(r[0]..r[1])
    }
}

pub(crate) fn normal(rng: &mut impl Rng) -> f64 {
    rng.sample(StandardNormal)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default corridor with scenery, lit evenly and without noise or white balance, so
    /// that a pixel is exactly the colour of what it sees.
    fn noiseless_world() -> World {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../programs/worlds/corridor.toml");
        let mut world = World::load(&path).unwrap();
        let cam = &mut world.camera;
        cam.flicker_sd = 0.0;
        cam.pixel_noise_sd = 0.0;
        cam.auto_white_balance = false;
        cam.scenery = Some(SceneSpec {
            ceiling_cm: 270.0,
            ceiling_rgb: [0.9, 0.9, 0.9],
            door_rgb: [0.45, 0.3, 0.2],
            door_height_cm: 210.0,
            cross_wall_shade: 0.5,
            light_rgb: [1.0, 1.0, 1.0],
            light_size_cm: 60.0,
            light_spacing_cm: 300.0,
        });
        world.validate().unwrap();
        world
    }

    /// The pixel just above and left of the optical axis, seen from (x, y) facing `heading_deg`.
    fn pixel_left_of_axis(world: &World, x: f64, y: f64, heading_deg: f64) -> [f32; 3] {
        let scenery = Scenery::new(world);
        let pose = Pose {
            x,
            y,
            theta: heading_deg.to_radians(),
        };
        let light = Lighting {
            brightness: 1.0,
            tint: [1.0; 3],
            gradient: 0.0,
        };
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let backdrop = Backdrop::at(scenery.as_ref(), pose);
        let image = render(&world.camera, &light, &[], backdrop, &mut rng);
        let at = ((IMAGE_HEIGHT / 2 - 1) * IMAGE_WIDTH + IMAGE_WIDTH / 2 - 1) * 3;
        [image[at], image[at + 1], image[at + 2]]
    }

    fn as_pixel(c: Rgb) -> [f32; 3] {
        c.map(|v| v as f32)
    }

    #[test]
    fn the_end_wall_fills_the_middle_of_the_picture_only_when_near() {
        let world = noiseless_world();
        let end_wall = as_pixel(world.camera.wall_rgb.map(|c| c * 0.5));
        assert_eq!(pixel_left_of_axis(&world, 125.0, 2450.0, 90.0), end_wall);
        assert_ne!(pixel_left_of_axis(&world, 125.0, 1000.0, 90.0), end_wall);
        assert_eq!(pixel_left_of_axis(&world, 125.0, 150.0, 270.0), end_wall);
    }

    #[test]
    fn a_door_is_seen_only_where_the_wall_has_one() {
        let world = noiseless_world();
        let door = as_pixel([0.45, 0.3, 0.2]);
        // West doors are centred at y = 650 and 1050; facing west, "left" is south.
        assert_eq!(pixel_left_of_axis(&world, 125.0, 1060.0, 180.0), door);
        assert_eq!(
            pixel_left_of_axis(&world, 125.0, 850.0, 180.0),
            as_pixel(world.camera.wall_rgb)
        );
        // The niche at y = 1450 on the east wall has a door at its back, here 110 cm away.
        assert_eq!(pixel_left_of_axis(&world, 200.0, 1440.0, 0.0), door);
    }

    #[test]
    fn without_scenery_the_picture_does_not_depend_on_the_pose() {
        let mut world = noiseless_world();
        world.camera.scenery = None;
        let plain = as_pixel(world.camera.wall_rgb);
        for (x, y, heading) in [(125.0, 2450.0, 90.0), (125.0, 1060.0, 180.0)] {
            assert_eq!(pixel_left_of_axis(&world, x, y, heading), plain);
        }
    }
}
