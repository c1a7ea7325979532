// A transform from Body to World cannot be applied to a point already in World.
use frames3d::typed::{Point3, Transform, Vec3};

enum Body {}
enum World {}

fn main() {
    let body_to_world = Transform::<Body, World>::translation(Vec3::X);
    let p = Point3::<World>::new(1.0, 2.0, 3.0);
    let _ = body_to_world * p;
}
