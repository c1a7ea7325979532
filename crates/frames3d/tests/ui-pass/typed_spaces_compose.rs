// The control for tests/ui: the same operations with matching spaces compile and run, and
// untyped code writes no space at all.
use frames3d::typed::{Frame, Point3, Transform, Vec3};

enum Body {}
enum World {}
enum Camera {}

fn main() {
    let body_to_world = Transform::<Body, World>::translation(Vec3::X);
    let world_to_camera = Transform::<World, Camera>::rotation_z(1.0);
    let body_to_camera: Transform<Body, Camera> = world_to_camera * body_to_world;
    let p = Point3::<Body>::new(0.0, 1.0, 0.0);
    let in_camera: Point3<Camera> = body_to_camera * p;
    let back: Point3<Body> = body_to_camera.inverse() * in_camera;
    assert!((back - p).length() < 1e-6);

    let v = Vec3::<Body>::new(1.0, 0.0, 0.0) + Vec3::<Body>::new(0.0, 1.0, 0.0);
    let _moved: Point3<Body> = p + v;

    let frame = Frame::<Body, World>::standard();
    let _w: Point3<World> = frame.to_parent() * p;

    // A type ascription is enough too.
    let spun: Transform<Body, Body> = Transform::from_axis_angle(Vec3::Z, 0.5);
    let _s: Point3<Body> = spun * p;

    // Untyped, through the crate root's aliases: no annotations anywhere.
    let q = frames3d::Transform::rotation_x(0.5) * frames3d::Point3::new(1.0, 2.0, 3.0);
    let r = frames3d::Point3::ORIGIN + (q - frames3d::Point3::ORIGIN);
    println!("{r:?}");
}
