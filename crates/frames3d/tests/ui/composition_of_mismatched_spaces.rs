// Composing A→B with C→D (instead of B→C) does not compile.
use frames3d::typed::Transform;

enum A {}
enum B {}
enum C {}
enum D {}

fn main() {
    let ab = Transform::<A, B>::rotation_x(1.0);
    let cd = Transform::<C, D>::rotation_y(1.0);
    let _ = cd * ab;
}
