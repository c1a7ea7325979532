// A point of one space does not move by a vector of another.
use frames3d::typed::{Point3, Vec3};

enum Body {}
enum World {}

fn main() {
    let p = Point3::<Body>::new(1.0, 0.0, 0.0);
    let v = Vec3::<World>::new(0.0, 1.0, 0.0);
    let _ = p + v;
}
