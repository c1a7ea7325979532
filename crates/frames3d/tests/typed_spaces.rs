//! The two-space program of `docs/typed-spaces.md`, as a glam user writes it and as frames3d
//! lets them: both run, give the same numbers, and the page shows exactly this code.

use std::f32::consts::FRAC_PI_2;

/// glam: every point and direction is a `Vec3`; which space it is in lives in the names.
fn with_glam() -> (glam::Vec3, glam::Vec3) {
    // glam-begin
    use glam::{Affine3A, Quat, Vec3};

    // Where the robot stands: body coordinates → world coordinates.
    let body_to_world =
        Affine3A::from_rotation_translation(Quat::from_rotation_z(FRAC_PI_2), Vec3::new(10.0, 0.0, 0.0));
    let world_to_body = body_to_world.inverse(); // a 3×3 inversion

    let sensor = Vec3::new(1.0, 0.0, 0.5); // on the robot: a point, in body coordinates
    let goal = Vec3::new(10.0, 5.0, 0.0); // a point, in world coordinates

    let sensor_in_world = body_to_world.transform_point3(sensor);
    let to_goal = goal - sensor_in_world; // a direction, in world coordinates
    let heading = world_to_body.transform_vector3(to_goal).normalize_or_zero();
    // Compiles, and is wrong: `body_to_world.transform_point3(goal)`,
    // `world_to_body.transform_point3(to_goal)`.
    // glam-end
    (sensor_in_world, heading)
}

/// frames3d: the same program with the spaces in the types.
fn with_frames3d() -> Result<(frames3d::typed::Point3<World>, frames3d::typed::Vec3<Body>), frames3d::Error> {
    // frames3d-begin
    use frames3d::typed::{Point3, Transform, Vec3};

    // Where the robot stands: body coordinates → world coordinates.
    let body_to_world = Transform::<Body, World>::rotation_z(FRAC_PI_2)
        .then(Transform::translation(Vec3::new(10.0, 0.0, 0.0)));
    let world_to_body = body_to_world.inverse(); // exact, and free: carried along

    let sensor = Point3::<Body>::new(1.0, 0.0, 0.5);
    let goal = Point3::<World>::new(10.0, 5.0, 0.0);

    let sensor_in_world = body_to_world * sensor; // Point3<World>
    let to_goal = goal - sensor_in_world; // Vec3<World>: point − point
    let heading = (world_to_body * to_goal).try_normalize()?; // Vec3<Body>
    // Do not compile: `body_to_world * goal` (goal is in World), `sensor + goal` (two points).
    // frames3d-end
    Ok((sensor_in_world, heading))
}

enum World {}
enum Body {}

#[test]
fn both_programs_agree() {
    let (gs, gh) = with_glam();
    let (fs, fh) = with_frames3d().unwrap();
    assert!((glam::Vec3::from_array(fs.to_array()) - gs).length() < 1e-5, "{fs:?} {gs:?}");
    assert!((glam::Vec3::from_array(fh.to_array()) - gh).length() < 1e-6, "{fh:?} {gh:?}");
    // The sensor at (1, 0, 0.5) in the body, turned 90° and moved: (10, 1, 0.5) in the world.
    assert!((fs - frames3d::typed::Point3::new(10.0, 1.0, 0.5)).length() < 1e-5);
    // The goal is 4 m along world y from it and 0.5 m down: ahead of the robot, along its +x.
    assert!((fh - frames3d::typed::Vec3::new(4.0, 0.0, -0.5).normalize_or_zero()).length() < 1e-5);
}

/// The page quotes both programs exactly as they are here.
#[test]
fn the_page_shows_this_code() {
    let page = include_str!("../../../docs/typed-spaces.md");
    let this = include_str!("typed_spaces.rs");
    for name in ["glam", "frames3d"] {
        let (a, b) = (format!("// {name}-begin\n"), format!("    // {name}-end"));
        let start = this.find(&a).unwrap() + a.len();
        let body: String = this[start..this.find(&b).unwrap()]
            .lines()
            .map(|l| l.strip_prefix("    ").unwrap_or(l))
            .map(|l| format!("{l}\n"))
            .collect();
        assert!(page.contains(&body), "docs/typed-spaces.md does not show the {name} program:\n{body}");
    }
}
