//! Built-in level-set paths, each with exact gradient and Hessian, and [`Shape`], a closed enum
//! over them for code that picks the path at run time. Place any of them with
//! [`Placed`](crate::Placed).

mod circle;
mod ellipse;
mod line;
#[cfg(any(
    feature = "line",
    feature = "circle",
    feature = "ellipse",
    feature = "sinusoid"
))]
mod shape;
mod sinusoid;

pub use circle::Circle;
pub use ellipse::Ellipse;
pub use line::Line;
#[cfg(any(
    feature = "line",
    feature = "circle",
    feature = "ellipse",
    feature = "sinusoid"
))]
pub use shape::Shape;
pub use sinusoid::Sinusoid;
