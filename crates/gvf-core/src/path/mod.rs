//! Built-in level-set paths, each with exact gradient and Hessian, and [`Shape`], a closed enum
//! over them for code that picks the path at run time. Place any of them with
//! [`Placed`](crate::Placed).

mod circle;
mod ellipse;
mod line;
mod shape;
mod sinusoid;

pub use circle::Circle;
pub use ellipse::Ellipse;
pub use line::Line;
pub use shape::Shape;
pub use sinusoid::Sinusoid;
