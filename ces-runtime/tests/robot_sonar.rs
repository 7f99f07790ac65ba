//! Sonar geometry against distances computed by hand, in a plain 2 m × 10 m box and in the
//! default corridor.

use ces_runtime::robot::{CorridorSpec, Driver, HomeSpec, Place, Pose, Simulator, World};
use std::f64::consts::FRAC_PI_2;
use std::path::Path;

fn corridor() -> World {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/worlds/corridor.toml");
    World::load(&path).expect("the default world loads")
}

/// A box without doors, people or noise: x in [0, 200], y in [0, 1000]; robot radius 20 at
/// (100, 500) facing +y.
fn plain() -> World {
    let mut w = corridor();
    w.corridor = CorridorSpec {
        length_cm: 1000.0,
        width_cm: 200.0,
    };
    w.doors.west_y_cm.clear();
    w.doors.east_y_cm.clear();
    w.niches.clear();
    w.people.count = 0;
    w.missions.clear();
    w.locations.home = HomeSpec {
        x_cm: 100.0,
        y_cm: 500.0,
        heading_deg: 90.0,
    };
    w.locations.a = Place {
        x_cm: 100.0,
        y_cm: 700.0,
    };
    w.locations.b = Place {
        x_cm: 100.0,
        y_cm: 900.0,
    };
    w.robot.radius_cm = 20.0;
    let s = &mut w.sonar;
    s.offset_deg = 0.0;
    s.cone_deg = 25.0;
    s.rays = 7;
    s.max_range_cm = 300.0;
    s.min_range_cm = 10.0;
    s.specular_deg = 35.0;
    s.specular_max_prob = 1.0;
    s.noise_sd_cm = 0.0;
    s.noise_rel = 0.0;
    s.dropout_prob = 0.0;
    w
}

fn scan(world: World, pose: Pose) -> [f32; 24] {
    let mut sim = Simulator::new(world, 1, Driver::Program).unwrap();
    sim.set_pose(pose);
    sim.sonar()
}

fn close(actual: f32, expected: f64) {
    assert!(
        (f64::from(actual) - expected).abs() < 1e-3,
        "reading {actual}, expected {expected}"
    );
}

#[test]
fn perpendicular_walls_read_their_distance_from_the_rim() {
    let s = scan(
        plain(),
        Pose {
            x: 100.0,
            y: 500.0,
            theta: FRAC_PI_2,
        },
    );
    // Sonar 6 points 90° clockwise of north: east, 100 cm from the centre, 20 of them robot.
    close(s[6], 80.0);
    close(s[18], 80.0);
    // The end walls are 480 cm from the rim: beyond the 300 cm range.
    close(s[0], 300.0);
    close(s[12], 300.0);
    let s = scan(
        plain(),
        Pose {
            x: 60.0,
            y: 200.0,
            theta: FRAC_PI_2,
        },
    );
    close(s[12], 180.0);
    close(s[18], 40.0);
    close(s[6], 120.0);
}

#[test]
fn clockwise_numbering_makes_table_3s_east_sonar_point_east() {
    // C-04: i = (int)(theta / M_PI * 12) is the east sonar, for any heading.
    for theta in [0.1f64, 1.0, 2.0, 3.0, 4.0, 5.0, 6.2] {
        let s = scan(
            plain(),
            Pose {
                x: 100.0,
                y: 500.0,
                theta,
            },
        );
        let i = (theta / std::f64::consts::PI * 12.0) as usize;
        let j = (i + 12) % 24;
        // East and west walls are 100 cm from the centre; the sonar's axis is within 15° of
        // the normal, so the cone holds a ray within 2.1° of it.
        for k in [i, j] {
            assert!(
                (75.0..=81.0).contains(&s[k]),
                "theta {theta}: sonar {k} = {}",
                s[k]
            );
        }
    }
}

#[test]
fn an_oblique_wall_echoes_from_the_cone_edge() {
    let s = scan(
        plain(),
        Pose {
            x: 100.0,
            y: 500.0,
            theta: FRAC_PI_2,
        },
    );
    // Sonar 3: axis 45° from the east wall's normal, edge ray at 32.5° (within 35°). The sensor
    // is at x = 100 + 20 cos 45°.
    let gap = 100.0 - 20.0 * 45f64.to_radians().cos();
    close(s[3], gap / 32.5f64.to_radians().cos());
    // Sonar 4: axis 30° off, nearest ray 17.5° off.
    let gap = 100.0 - 20.0 * 30f64.to_radians().cos();
    close(s[4], gap / 17.5f64.to_radians().cos());
}

#[test]
fn a_steep_wall_reflects_the_beam_away() {
    // Sonar 2: every ray is 47.5° to 72.5° off the east wall's normal.
    let s = scan(
        plain(),
        Pose {
            x: 100.0,
            y: 500.0,
            theta: FRAC_PI_2,
        },
    );
    close(s[2], 300.0);
    close(s[22], 300.0);
    let mut far = plain();
    far.sonar.specular_max_prob = 0.0;
    far.sonar.far_cm = [200.0, 250.0];
    let s = scan(
        far,
        Pose {
            x: 100.0,
            y: 500.0,
            theta: FRAC_PI_2,
        },
    );
    for k in [2, 22] {
        assert!((200.0..=250.0).contains(&s[k]), "sonar {k} = {}", s[k]);
    }
}

#[test]
fn a_person_in_front_reads_their_distance() {
    let mut w = plain();
    w.missions = vec![ces_runtime::robot::Mission {
        wait_s: 0.0,
        gesture: ces_runtime::robot::Gesture::None,
        show_s: 100.0,
    }];
    w.carrier.distance_cm = [150.0, 150.0];
    w.carrier.lateral_cm = [0.0, 0.0];
    w.carrier.radius_cm = 22.0;
    let mut sim = Simulator::new(w, 1, Driver::Program).unwrap();
    close(sim.sonar()[0], 300.0);
    assert!(sim.advance());
    // The carrier stands 150 cm ahead of the centre: 150 - 20 (robot) - 22 (carrier).
    close(sim.sonar()[0], 108.0);
}

#[test]
fn the_niche_by_a_is_deeper_than_the_wall() {
    let mut w = corridor();
    w.people.count = 0;
    w.sonar.noise_sd_cm = 0.0;
    w.sonar.noise_rel = 0.0;
    w.sonar.dropout_prob = 0.0;
    let mut sim = Simulator::new(w, 3, Driver::Program).unwrap();
    sim.set_pose(Pose {
        x: 125.0,
        y: 1450.0,
        theta: FRAC_PI_2,
    });
    // East wall at 250, niche 60 deep, robot radius 26.
    close(sim.sonar()[6], 250.0 + 60.0 - 125.0 - 26.0);
    sim.set_pose(Pose {
        x: 125.0,
        y: 1000.0,
        theta: FRAC_PI_2,
    });
    close(sim.sonar()[6], 250.0 - 125.0 - 26.0);
}

#[test]
fn noise_has_the_configured_spread() {
    let mut w = plain();
    w.sonar.noise_sd_cm = 2.0;
    w.sonar.noise_rel = 0.01;
    let mut sim = Simulator::new(w, 7, Driver::Program).unwrap();
    let mut values = Vec::new();
    for _ in 0..400 {
        values.push(f64::from(sim.sonar()[6]));
        assert!(sim.advance());
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let sd = (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    // s.d. = 2 + 0.01 × 80 = 2.8 cm.
    assert!((mean - 80.0).abs() < 0.5, "mean {mean}");
    assert!((2.4..3.2).contains(&sd), "sd {sd}");
}
