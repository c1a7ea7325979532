// The control for tests/ui: the same operations with matching spaces compile and run, and
// untyped code writes no space at all.
use frames3d::{Frame, Point3, Transform, Vec3};

enum Body {}
enum World {}
enum Camera {}

fn main() {
    let body_to_world: Transform<Body, World> = Transform::translation(Vec3::X).cast_spaces();
    let world_to_camera: Transform<World, Camera> = Transform::rotation_z(1.0).cast_spaces();
    let body_to_camera: Transform<Body, Camera> = world_to_camera * body_to_world;
    let p = Point3::<Body>::new_in(0.0, 1.0, 0.0);
    let in_camera: Point3<Camera> = body_to_camera * p;
    let back: Point3<Body> = body_to_camera.inverse() * in_camera;
    assert!((back - p).length() < 1e-6);

    let v = Vec3::<Body>::new_in(1.0, 0.0, 0.0) + Vec3::<Body>::new_in(0.0, 1.0, 0.0);
    let _moved: Point3<Body> = p + v;

    let frame = Frame::<Body, World>::standard_in();
    let _w: Point3<World> = frame.to_parent() * p;

    // Untyped: no annotations anywhere.
    let q = Transform::rotation_x(0.5) * Point3::new(1.0, 2.0, 3.0);
    let _r = Point3::ORIGIN + (q - Point3::ORIGIN);
}
