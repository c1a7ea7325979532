//! Coordinate spaces as zero-sized type parameters.
//!
//! Points, vectors, normals, transforms and frames carry the space they live in as a type
//! parameter that costs nothing at run time. Mixing two spaces is a compile error; code that
//! does not care never names a space and gets [`Untyped`] (the crate root's aliases); code
//! that does imports the aliases of [`typed`](crate::typed).
//!
//! ```
//! use frames3d::typed::{Point3, Transform, Vec3};
//! enum World {}
//! enum Body {}
//!
//! // Body coordinates → world coordinates.
//! let to_world = Transform::<Body, World>::translation(Vec3::new(1.0, 0.0, 0.0));
//! let p = Point3::<Body>::new(0.0, 2.0, 0.0);
//! let q: Point3<World> = to_world * p;
//! assert_eq!(q.to_array(), [1.0, 2.0, 0.0]);
//! ```

/// The default space: for code that does not track coordinate spaces.
///
/// ```
/// use frames3d::{typed, Point3, Untyped};
/// let p: typed::Point3<Untyped> = typed::Point3::new(1.0, 2.0, 3.0);
/// let q: Point3 = p; // the crate root's aliases are in `Untyped`
/// assert_eq!(p, q);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Untyped;

/// Implements the derivable traits without bounds on the phantom space parameters.
macro_rules! impl_phantom_traits {
    ($name:ident < T $(, $sp:ident)* > { $($field:ident),* }) => {
        impl<T: Clone $(, $sp)*> Clone for $name<T $(, $sp)*> {
            #[inline]
            fn clone(&self) -> Self {
                Self { $($field: self.$field.clone(),)* space: core::marker::PhantomData }
            }
        }
        impl<T: Copy $(, $sp)*> Copy for $name<T $(, $sp)*> {}
        impl<T: PartialEq $(, $sp)*> PartialEq for $name<T $(, $sp)*> {
            #[inline]
            fn eq(&self, other: &Self) -> bool {
                true $(&& self.$field == other.$field)*
            }
        }
        impl<T: core::fmt::Debug $(, $sp)*> core::fmt::Debug for $name<T $(, $sp)*> {
            fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.debug_struct(stringify!($name))
                    $(.field(stringify!($field), &self.$field))*
                    .finish()
            }
        }
    };
}
pub(crate) use impl_phantom_traits;
