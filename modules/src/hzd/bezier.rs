use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;

/// A Bezier polynomial of degree M in the phase s (Westervelt et al., *Feedback Control of
/// Dynamic Bipedal Robot Locomotion*, eq. 6.18; the seed's G(s)Θ, one block per joint):
/// q_des(s) = Σ_{k=0}^{M} α_k·M!/(k!(M−k)!)·s^k(1−s)^{M−k}, with its derivatives
/// ∂q_des/∂s = M·Σ_{k<M}(α_{k+1} − α_k)·b_{k,M−1}(s) and ∂²q_des/∂s² = M(M−1)·Σ_{k<M−1}
/// (α_{k+2} − 2α_{k+1} + α_k)·b_{k,M−2}(s). M = (number of coefficients) − 1. s is not
/// clamped: outside [0, 1] the polynomial extrapolates (as the research reference does).
#[derive(Kind)]
#[kind(name = "bezier", family = "hzd")]
pub struct Bezier {
    /// phase s (0 at the start of a step, 1 at its end)
    #[input]
    s: Slot,
    /// q_des(s)
    #[output(dim = Dim::ANGLE)]
    y: Slot,
    /// ∂q_des/∂s
    #[output(dim = Dim::ANGLE)]
    dy_ds: Slot,
    /// ∂²q_des/∂s²
    #[output(dim = Dim::ANGLE)]
    d2y_ds2: Slot,
    /// α_0 … α_M, at least two
    #[param(dim = Dim::ANGLE)]
    coefficients: Vec<f64>,
    /// a constant added to q_des (the same as adding it to every α_k: the Bernstein basis sums
    /// to one); `rabbit_vc`'s `lean` shifts both hips' constraints by it
    #[param(dim = Dim::ANGLE, default = 0.0)]
    offset: f64,
    /// M·(α_{k+1} − α_k)
    d1: Vec<f64>,
    /// M(M−1)·(α_{k+2} − 2α_{k+1} + α_k)
    d2: Vec<f64>,
}

/// Σ c_k·C(n,k)·s^k(1−s)^{n−k}, n = c.len() − 1 (0 for an empty list).
pub fn bernstein_sum(c: &[f64], s: f64) -> f64 {
    let Some(n) = c.len().checked_sub(1) else {
        return 0.0;
    };
    let t = 1.0 - s;
    let mut binom = 1.0;
    let mut sum = 0.0;
    for (k, ck) in c.iter().enumerate() {
        sum += ck * binom * s.powi(k as i32) * t.powi((n - k) as i32);
        binom = binom * (n - k) as f64 / (k + 1) as f64;
    }
    sum
}

impl Module for Bezier {
    fn init(&mut self, b: &Build) -> Result<(), BuildError> {
        let a = &self.coefficients;
        if a.len() < 2 {
            return Err(b.param_error(
                "coefficients",
                "a Bezier polynomial needs at least two coefficients (degree M ≥ 1)",
            ));
        }
        let m = (a.len() - 1) as f64;
        self.d1 = a.windows(2).map(|w| m * (w[1] - w[0])).collect();
        self.d2 = a
            .windows(3)
            .map(|w| m * (m - 1.0) * (w[2] - 2.0 * w[1] + w[0]))
            .collect();
        Ok(())
    }
    fn output(&mut self, s: &mut Signals) {
        let x = s.get(self.s);
        s.set(self.y, bernstein_sum(&self.coefficients, x) + self.offset);
        s.set(self.dy_ds, bernstein_sum(&self.d1, x));
        s.set(self.d2y_ds2, bernstein_sum(&self.d2, x));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::harness::Harness;
    use spinet_engine::kind::ParamValue::{List, Number};

    fn near(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }

    #[test]
    fn cubic_by_hand() {
        // α = [0, 1, 3, 2], M = 3: q(s) = 3s(1−s)² + 9s²(1−s) + 2s³.
        // At s = 0.5: 3·0.125 + 9·0.125 + 0.25 = 1.75.
        // q′ = 3[(1−0)(1−s)² + (3−1)·2s(1−s) + (2−3)s²] = 3[0.25 + 1 − 0.25] = 3 at s = 0.5.
        // q″ = 6[(3 − 2 + 0)(1−s) + (2 − 6 + 1)s] = 6[0.5 − 1.5] = −6 at s = 0.5.
        let mut h = Harness::new(
            &Bezier::decl(),
            &[("coefficients", List(vec![0.0, 1.0, 3.0, 2.0]))],
            0.001,
        )
        .unwrap();
        h.set("s", 0.5);
        h.tick();
        near(h.get("y"), 1.75);
        near(h.get("dy_ds"), 3.0);
        near(h.get("d2y_ds2"), -6.0);
        // The ends interpolate α_0 and α_M; the end slopes are M(α_1 − α_0) and M(α_M − α_{M−1}).
        h.set("s", 0.0);
        h.tick();
        near(h.get("y"), 0.0);
        near(h.get("dy_ds"), 3.0);
        h.set("s", 1.0);
        h.tick();
        near(h.get("y"), 2.0);
        near(h.get("dy_ds"), -3.0);
        // Derivatives agree with finite differences at an arbitrary s.
        let f = |x: f64| bernstein_sum(&[0.0, 1.0, 3.0, 2.0], x);
        let (x, e) = (0.3, 1e-5);
        h.set("s", x);
        h.tick();
        assert!((h.get("dy_ds") - (f(x + e) - f(x - e)) / (2.0 * e)).abs() < 1e-8);
        assert!((h.get("d2y_ds2") - (f(x + e) - 2.0 * f(x) + f(x - e)) / (e * e)).abs() < 1e-4);
        assert!(
            Harness::new(&Bezier::decl(), &[("coefficients", List(vec![1.0]))], 0.001).is_err()
        );
    }

    #[test]
    fn an_offset_is_every_coefficient_shifted() {
        let run = |coefficients: Vec<f64>, offset: f64| {
            let params = [
                ("coefficients", List(coefficients)),
                ("offset", Number(offset)),
            ];
            let mut h = Harness::new(&Bezier::decl(), &params, 0.001).unwrap();
            h.set("s", 0.3);
            h.tick();
            [h.get("y"), h.get("dy_ds"), h.get("d2y_ds2")]
        };
        let shifted = run(vec![0.25, 1.25, 3.25, 2.25], 0.0);
        let offset = run(vec![0.0, 1.0, 3.0, 2.0], 0.25);
        for (a, b) in shifted.iter().zip(offset) {
            near(*a, b);
        }
    }
}
