//! The composite law as a whole: no NaN anywhere, constructor errors, closed-loop convergence.

mod closed_loop;
mod coordination;
mod errors;
mod finite;
mod hybrid;
mod infeasible;
mod lag;
mod magnitudes;
mod neighbours;
