// Vectors of two different frames do not add.
use frames3d::typed::Vec3;

enum Body {}
enum World {}

fn main() {
    let a = Vec3::<Body>::new(1.0, 0.0, 0.0);
    let b = Vec3::<World>::new(0.0, 1.0, 0.0);
    let _ = a + b;
}
