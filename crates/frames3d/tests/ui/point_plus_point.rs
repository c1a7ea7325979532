// A sum of two points means nothing (only affine combinations do).
use frames3d::Point3;

fn main() {
    let p = Point3::new(1.0, 2.0, 3.0);
    let q = Point3::new(4.0, 5.0, 6.0);
    let _ = p + q;
}
