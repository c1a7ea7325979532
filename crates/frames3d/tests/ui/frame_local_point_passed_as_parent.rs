// A frame's to_parent transform takes local points; a parent point is refused.
use frames3d::typed::{Frame, Point3};

enum Body {}
enum World {}

fn main() {
    let frame = Frame::<Body, World>::standard();
    let world_point = Point3::<World>::new(1.0, 0.0, 0.0);
    let _ = frame.to_parent() * world_point;
}
