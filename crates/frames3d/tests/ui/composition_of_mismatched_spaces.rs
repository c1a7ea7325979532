// Composing A→B with C→D (instead of B→C) does not compile.
use frames3d::Transform;

enum A {}
enum B {}
enum C {}
enum D {}

fn main() {
    let ab: Transform<A, B> = Transform::rotation_x(1.0).cast_spaces();
    let cd: Transform<C, D> = Transform::rotation_y(1.0).cast_spaces();
    let _ = cd * ab;
}
