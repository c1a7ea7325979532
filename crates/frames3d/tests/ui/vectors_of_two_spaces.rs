// Vectors of two different frames do not add.
use frames3d::Vec3;

enum Body {}
enum World {}

fn main() {
    let a = Vec3::<Body>::new_in(1.0, 0.0, 0.0);
    let b = Vec3::<World>::new_in(0.0, 1.0, 0.0);
    let _ = a + b;
}
