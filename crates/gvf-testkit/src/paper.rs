//! The paper's two cases (Yao et al., Sec. IV; guidance-math.md, "Paper scenarios") as core
//! objects, the same numbers as the shipped scenarios [`CASE1_FILE`] and [`CASE2_FILE`] (a test
//! of this crate reads both files and compares).

use gvf_core::math::lit;
use gvf_core::{
    Blend, Circle, Circulation, Gains, Guidance, LevelSet, Obstacle, Real, Sinusoid, TargetMotion,
    Vec2,
};

/// Case 1's scenario, relative to the workspace root.
pub const CASE1_FILE: &str = "scenarios/paper-case1-static-sinusoid.toml";
/// Case 2's scenario, relative to the workspace root.
pub const CASE2_FILE: &str = "scenarios/paper-case2-moving-circle.toml";

/// A case's parts, to be edited before [`Case::guidance`] builds the law (no wind).
#[derive(Clone, Debug)]
pub struct Case<T: Real, L> {
    /// The path `φ = 0` in the target frame.
    pub path: L,
    /// The target frame's motion.
    pub target: TargetMotion<T>,
    /// The two obstacles, `O1` and `O2`.
    pub obstacles: [Obstacle<T>; 2],
    /// `k_p1, k_p2, k_o1, k_o2`.
    pub gains: Gains<T>,
    /// `l_p, l_o`.
    pub blend: Blend<T>,
    /// The airspeed `u`, m/s.
    pub speed: T,
}

fn v2<T: Real>(x: f64, y: f64) -> Vec2<T> {
    Vec2::new(lit(x), lit(y))
}

fn obstacle<T: Real>(center: [f64; 2], reactive: f64, repulsive: f64) -> Obstacle<T> {
    Obstacle::new(v2(center[0], center[1]), lit(reactive), lit(repulsive))
        .expect("the paper's obstacles are valid")
}

/// Case 1: the static sinusoid `y = 20 sin(2π x / 25)` (m), `O1` at (35, 5) m with radii 10
/// and 3 m, `O2` at (65, −18) m with 12 and 5 m; `k_p = (1, 1)`, `k_o = (0.001, 0.5)`,
/// `l_p = 100`, `l_o = 1`, `u = 1` m/s.
pub fn case1<T: Real>() -> Case<T, Sinusoid<T>> {
    let k = 2.0 * core::f64::consts::PI / 25.0;
    Case {
        path: Sinusoid::new(lit(20.0), lit(k), T::zero()).expect("a valid sinusoid"),
        target: TargetMotion::new(Vec2::zeros(), Vec2::zeros(), T::zero(), T::zero())
            .expect("a static target"),
        obstacles: [
            obstacle([35.0, 5.0], 10.0, 3.0),
            obstacle([65.0, -18.0], 12.0, 5.0),
        ],
        gains: Gains::new(lit(1.0), lit(1.0), lit(0.001), lit(0.5)).expect("valid gains"),
        blend: Blend::new(lit(100.0), lit(1.0)).expect("a valid blend"),
        speed: T::one(),
    }
}

/// Case 2: the circle of 6 m round a target moving east at 0.3 m/s, `O1` at (30, 20) m with
/// radii 8 and 3 m, `O2` at (40, 50) m with 6 and 2 m; `k_p = (0.1, 1)`, `k_o = (0.1, 1)`,
/// `l_p = 100`, `l_o = 1`, `u = 1` m/s.
pub fn case2<T: Real>() -> Case<T, Circle<T>> {
    Case {
        path: Circle::new(lit(6.0)).expect("a valid circle"),
        target: TargetMotion::new(Vec2::zeros(), v2(0.3, 0.0), T::zero(), T::zero())
            .expect("a valid target"),
        obstacles: [
            obstacle([30.0, 20.0], 8.0, 3.0),
            obstacle([40.0, 50.0], 6.0, 2.0),
        ],
        gains: Gains::new(lit(0.1), lit(1.0), lit(0.1), lit(1.0)).expect("valid gains"),
        blend: Blend::new(lit(100.0), lit(1.0)).expect("a valid blend"),
        speed: T::one(),
    }
}

impl<T: Real, L: LevelSet<T>> Case<T, L> {
    /// The case with `path` in place of its own (the same path as a formula, say).
    pub fn on<M: LevelSet<T>>(self, path: M) -> Case<T, M> {
        Case {
            path,
            target: self.target,
            obstacles: self.obstacles,
            gains: self.gains,
            blend: self.blend,
            speed: self.speed,
        }
    }

    /// The case with every obstacle circulating `circulation`.
    pub fn circulation(mut self, circulation: Circulation) -> Self {
        self.obstacles = self.obstacles.map(|o| o.with_circulation(circulation));
        self
    }

    /// The law of the case, in still air.
    pub fn guidance(self) -> Guidance<T, L, [Obstacle<T>; 2]> {
        Guidance::new(
            self.path,
            self.target,
            self.obstacles,
            self.gains,
            self.blend,
            self.speed,
            Vec2::zeros(),
        )
        .expect("the paper's cases are valid")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(name: &str) -> toml::Table {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../..")
            .join(name);
        std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
            .parse()
            .unwrap()
    }

    fn num(t: &toml::Table, table: &str, key: &str) -> f64 {
        let v = &t[table][key];
        v.as_float()
            .or(v.as_integer().map(|i| i as f64))
            .unwrap_or_else(|| panic!("{table}.{key}: {v}"))
    }

    fn pair(v: &toml::Value) -> [f64; 2] {
        let a = v.as_array().unwrap();
        [a[0].as_float().unwrap(), a[1].as_float().unwrap()]
    }

    /// The case's parts equal the file's keys: gains, blend, speed, obstacles, target.
    fn same_as_file<L>(case: &Case<f64, L>, t: &toml::Table) {
        let g = &case.gains;
        let gains = [g.k_p1, g.k_p2, g.k_o1, g.k_o2];
        for (k, x) in ["k_p1", "k_p2", "k_o1", "k_o2"].into_iter().zip(gains) {
            assert_eq!(num(t, "gains", k), x, "gains.{k}");
        }
        assert_eq!(num(t, "blend", "l_p"), case.blend.l_p);
        assert_eq!(num(t, "blend", "l_o"), case.blend.l_o);
        let vehicle = &t["vehicles"].as_array().unwrap()[0];
        assert_eq!(vehicle["speed"].as_float(), Some(case.speed));
        let obstacles = t["obstacles"].as_array().unwrap();
        assert_eq!(obstacles.len(), case.obstacles.len());
        for (o, want) in case.obstacles.iter().zip(obstacles) {
            let c = o.center_at(0.0);
            assert_eq!(pair(&want["center"]), [c.x, c.y]);
            assert_eq!(
                want["reactive_radius"].as_float(),
                Some(o.reactive_radius())
            );
            assert_eq!(
                want["repulsive_radius"].as_float(),
                Some(o.repulsive_radius())
            );
        }
        let velocity = t.get("target").and_then(|t| t.get("velocity"));
        let v = case.target.velocity;
        assert_eq!(velocity.map_or([0.0; 2], pair), [v.x, v.y]);
    }

    #[test]
    fn case1_is_the_shipped_scenario() {
        let (case, t) = (case1::<f64>(), file(CASE1_FILE));
        same_as_file(&case, &t);
        let (a, k, phase) = case.path.parameters();
        assert_eq!(num(&t, "path", "amplitude"), a);
        assert_eq!(
            2.0 * core::f64::consts::PI / num(&t, "path", "wavelength"),
            k
        );
        assert_eq!(phase, 0.0);
        assert!(case.guidance().obstacles().len() == 2);
    }

    #[test]
    fn case2_is_the_shipped_scenario() {
        let (case, t) = (case2::<f64>(), file(CASE2_FILE));
        same_as_file(&case, &t);
        assert_eq!(num(&t, "path", "radius"), case.path.radius());
        let g = case.circulation(Circulation::Cw).guidance();
        assert!(
            g.obstacles()
                .iter()
                .all(|o| o.circulation() == Circulation::Cw)
        );
    }
}
