//! Property tests of the kinematic identities and of the never-NaN contract.
#![cfg(feature = "libm")]
#![expect(clippy::float_cmp, reason = "these tests check exact results")]

use core::f64::consts::PI;
use diffdrive::{
    Gaussian, Geometry, GoalErrors, Integrator, MotorModel, Motors, Pose, Reference, Saturation,
    TrackingErrors, Twist, WheelLimits, WheelSpeeds, goal_errors, tracking_errors, wrap_angle,
};
use proptest::prelude::*;

fn geometry() -> impl Strategy<Value = Geometry<f64>> {
    (0.01..0.5_f64, 0.05..2.0_f64).prop_map(|(r, d)| Geometry::<f64>::try_new(r, d).unwrap())
}

fn speed() -> impl Strategy<Value = f64> {
    -50.0..50.0_f64
}

fn pose() -> impl Strategy<Value = Pose<f64>> {
    (-100.0..100.0_f64, -100.0..100.0_f64, -10.0..10.0_f64).prop_map(|(x, y, t)| Pose::new(x, y, t))
}

/// Any f64, with the awkward values over-represented.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(f64::MAX),
        Just(f64::MIN_POSITIVE),
        -1e3..1e3_f64,
        any::<f64>(),
    ]
}

const INTEGRATORS: [Integrator; 3] = [Integrator::ExactArc, Integrator::Rk4, Integrator::Euler];

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

/// `p` moved rigidly: rotated by `phi` about the origin, then shifted by (`dx`, `dy`).
fn moved(p: Pose<f64>, phi: f64, dx: f64, dy: f64) -> Pose<f64> {
    let (s, c) = phi.sin_cos();
    Pose::new(
        c * p.x_m - s * p.y_m + dx,
        s * p.x_m + c * p.y_m + dy,
        p.theta_rad + phi,
    )
}

proptest! {
    #[test]
    fn tracking_errors_are_frame_free(
        p in pose(), r in pose(), v in -2.0..2.0_f64, w in -3.0..3.0_f64,
        phi in -10.0..10.0_f64, dx in -50.0..50.0_f64, dy in -50.0..50.0_f64,
    ) {
        // Moving the robot and its reference together leaves the error as it was.
        let twist = Twist::new(v, w);
        let e = tracking_errors(p, &Reference { pose: r, twist });
        let f = tracking_errors(moved(p, phi, dx, dy), &Reference { pose: moved(r, phi, dx, dy), twist });
        prop_assert!(close(e.e_x_m, f.e_x_m, 1e-9) && close(e.e_y_m, f.e_y_m, 1e-9), "{e:?} {f:?}");
        prop_assert!(close(wrap_angle(e.e_theta_rad - f.e_theta_rad), 0.0, 1e-9));
        prop_assert!(e.e_theta_rad > -PI && e.e_theta_rad <= PI);
        // The distance is the distance between the positions.
        let d = (r.x_m - p.x_m).hypot(r.y_m - p.y_m);
        prop_assert!(close(e.distance_m(), d, 1e-12));
    }

    #[test]
    fn tracking_errors_never_nan(
        x in any_f64(), y in any_f64(), th in any_f64(), rx in any_f64(), rt in any_f64(), v in any_f64(),
    ) {
        let e = tracking_errors(Pose::new(x, y, th), &Reference { pose: Pose::new(rx, 0.5, rt), twist: Twist::new(v, 0.1) });
        prop_assert!(e.e_x_m.is_finite() && e.e_y_m.is_finite() && e.e_theta_rad.is_finite());
        prop_assert!(e.reference.pose.is_finite() && e.reference.twist.v_mps.is_finite());
        if !(x.is_finite() && y.is_finite() && th.is_finite() && rx.is_finite() && rt.is_finite() && v.is_finite()) {
            prop_assert_eq!(e, TrackingErrors::default());
        }
    }

    #[test]
    fn wheel_twist_round_trip(g in geometry(), r in speed(), l in speed()) {
        let w = WheelSpeeds::new(r, l);
        let back = g.wheel_speeds(g.twist(w));
        prop_assert!(close(back.right_radps, r, 1e-12) && close(back.left_radps, l, 1e-12));
        let t = Twist::new(r * 0.1, l * 0.1);
        let back = g.twist(g.wheel_speeds(t));
        prop_assert!(close(back.v_mps, t.v_mps, 1e-12));
        prop_assert!(close(back.omega_radps, t.omega_radps, 1e-12));
    }

    #[test]
    fn equal_wheels_straight_opposite_wheels_spin(g in geometry(), s in speed(), p in pose()) {
        let straight = g.twist(WheelSpeeds::new(s, s));
        prop_assert_eq!(straight.omega_radps, 0.0);
        let spin = g.twist(WheelSpeeds::new(s, -s));
        prop_assert_eq!(spin.v_mps, 0.0);
        for i in INTEGRATORS {
            let q = p.step(straight, 0.1, i);
            prop_assert_eq!(q.theta_rad, wrap_angle(p.theta_rad));
            // Moved along the heading.
            let along = (q.x_m - p.x_m) * p.theta_rad.cos() + (q.y_m - p.y_m) * p.theta_rad.sin();
            prop_assert!(close(along, straight.v_mps * 0.1, 1e-9));
            let q = p.step(spin, 0.1, i);
            prop_assert!(q.x_m == p.x_m && q.y_m == p.y_m);
        }
    }

    #[test]
    fn eq8_is_the_twist_form(g in geometry(), r in speed(), l in speed(), th in -PI..PI) {
        let rate = g.pose_rate(th, WheelSpeeds::new(r, l));
        let rr = g.wheel_radius_m();
        let d = g.track_width_m();
        prop_assert!(close(rate.x_mps, rr / 2.0 * th.cos() * (r + l), 1e-12));
        prop_assert!(close(rate.y_mps, rr / 2.0 * th.sin() * (r + l), 1e-12));
        prop_assert!(close(rate.theta_radps, rr / d * (r - l), 1e-12));
    }

    #[test]
    fn exact_arc_composes_and_keeps_the_turn_radius(
        p in pose(), v in -3.0..3.0_f64, w in -5.0..5.0_f64, a in 0.001..2.0_f64, b in 0.001..2.0_f64,
    ) {
        let tw = Twist::new(v, w);
        let two = p.step(tw, a, Integrator::ExactArc).step(tw, b, Integrator::ExactArc);
        let one = p.step(tw, a + b, Integrator::ExactArc);
        prop_assert!(close(two.x_m, one.x_m, 1e-12) && close(two.y_m, one.y_m, 1e-12));
        prop_assert!(wrap_angle(two.theta_rad - one.theta_rad).abs() < 1e-12);
        // Displacement never exceeds the path length.
        let moved = (one.x_m - p.x_m).hypot(one.y_m - p.y_m);
        prop_assert!(moved <= v.abs() * (a + b) * (1.0 + 1e-12) + 1e-12);
        if w.abs() > 1e-3 {
            // Same distance to the instantaneous centre of curvature.
            let rho = v / w;
            let (cx, cy) = (p.x_m - rho * p.theta_rad.sin(), p.y_m + rho * p.theta_rad.cos());
            let r1 = (one.x_m - cx).hypot(one.y_m - cy);
            prop_assert!(close(r1, rho.abs(), 1e-9));
        }
    }

    #[test]
    fn rk4_matches_exact_arc_at_small_dt(p in pose(), v in -3.0..3.0_f64, w in -5.0..5.0_f64) {
        let tw = Twist::new(v, w);
        let (mut a, mut r) = (p, p);
        for _ in 0..100 {
            a = a.step(tw, 0.01, Integrator::ExactArc);
            r = r.step(tw, 0.01, Integrator::Rk4);
        }
        // Simpson's local error is |v|·dt·(ω·dt)⁴/2880; allow 3× over 1 s.
        let bound = v.abs() * (w * 0.01).powi(4) / 1000.0 + 1e-12;
        prop_assert!((a.x_m - r.x_m).hypot(a.y_m - r.y_m) < bound);
    }

    #[test]
    fn step_never_panics_or_makes_nan(
        x in any_f64(), y in any_f64(), th in any_f64(), v in any_f64(), w in any_f64(), dt in any_f64(),
    ) {
        let p = Pose::new(x, y, th);
        for i in INTEGRATORS {
            let q = p.step(Twist::new(v, w), dt, i);
            if p.is_finite() {
                prop_assert!(q.is_finite(), "{:?} -> {:?}", p, q);
            } else {
                prop_assert_eq!(format!("{q:?}"), format!("{p:?}"));
            }
        }
    }

    #[test]
    fn wrap_is_in_range_and_a_multiple_of_two_pi_away(a in -1e6..1e6_f64) {
        let w = wrap_angle(a);
        prop_assert!(w > -PI && w <= PI);
        let turns = (a - w) / (2.0 * PI);
        prop_assert!((turns - turns.round()).abs() < 1e-6);
    }

    #[test]
    fn goal_errors_are_consistent(p in pose(), gx in -100.0..100.0_f64, gy in -100.0..100.0_f64) {
        let e = goal_errors(p, gx, gy);
        prop_assert!(e.distance_m >= 0.0);
        prop_assert!(e.angle_error_rad > -PI && e.angle_error_rad <= PI);
        prop_assert!(e.heading_rad > -PI && e.heading_rad <= PI);
        // Turning by the angle error faces the goal.
        let facing = Pose::new(p.x_m, p.y_m, p.theta_rad + e.angle_error_rad);
        prop_assert!(goal_errors(facing, gx, gy).angle_error_rad.abs() < 1e-9);
        // Driving D straight along θ_T arrives.
        let there = Pose::new(p.x_m, p.y_m, e.heading_rad)
            .step(Twist::new(e.distance_m, 0.0), 1.0, Integrator::ExactArc);
        prop_assert!(goal_errors(there, gx, gy).reached(1e-9));
    }

    /// The README's contract: goal errors of non-finite inputs are all zeros; otherwise never
    /// NaN, angles finite and wrapped, and the distance infinite only where it exceeds the
    /// `f64` range (finite positions whose difference, or its hypotenuse, overflows).
    #[test]
    fn goal_errors_never_nan(x in any_f64(), y in any_f64(), th in any_f64(), gx in any_f64(), gy in any_f64()) {
        let e = goal_errors(Pose::new(x, y, th), gx, gy);
        if [x, y, th, gx, gy].iter().all(|v| v.is_finite()) {
            prop_assert!(e.distance_m >= 0.0, "{:?}", e);
            prop_assert!(e.heading_rad > -PI && e.heading_rad <= PI, "{:?}", e);
            prop_assert!(e.angle_error_rad > -PI && e.angle_error_rad <= PI, "{:?}", e);
            if e.distance_m.is_infinite() {
                let (dx, dy) = (gx - x, gy - y);
                // Halves do not overflow: their hypotenuse is half the true distance.
                let half = (gx / 2.0 - x / 2.0).hypot(gy / 2.0 - y / 2.0);
                prop_assert!(
                    !dx.is_finite() || !dy.is_finite() || half >= f64::MAX / 2.0 * (1.0 - 1e-15),
                    "{:?} from finite differences {} {}", e, dx, dy
                );
            }
        } else {
            prop_assert_eq!(e, GoalErrors::default());
        }
    }

    #[test]
    fn saturation_respects_the_limit(m in 0.1..50.0_f64, r in any_f64(), l in any_f64()) {
        let lim = WheelLimits::<f64>::try_new(m).unwrap();
        let c = WheelSpeeds::new(r, l);
        for p in [Saturation::ClipEach, Saturation::ScaleBoth, Saturation::TurnPriority] {
            let s = lim.saturate(c, p);
            prop_assert!(s.is_finite());
            prop_assert!(s.right_radps.abs() <= m && s.left_radps.abs() <= m);
        }
    }

    #[test]
    fn saturation_policies_keep_what_they_promise(m in 0.1..50.0_f64, r in -200.0..200.0_f64, l in -200.0..200.0_f64) {
        let lim = WheelLimits::<f64>::try_new(m).unwrap();
        let c = WheelSpeeds::new(r, l);
        let s = lim.saturate(c, Saturation::ScaleBoth);
        // Same direction of each wheel and same ratio: same curvature.
        prop_assert!((s.right_radps * l - s.left_radps * r).abs() <= 1e-9 * (1.0 + r.abs() * l.abs()));
        let t = lim.saturate(c, Saturation::TurnPriority);
        if ((r - l) / 2.0).abs() <= m {
            prop_assert!(close(t.right_radps - t.left_radps, r - l, 1e-12));
        }
    }

    #[test]
    fn motors_never_overshoot(tau in 0.0..1.0_f64, acc in 1.0..1e3_f64, dt in 1e-4..0.5_f64, u in speed(), u0 in speed()) {
        let mut m = Motors::new(MotorModel::<f64>::try_new(tau, acc).unwrap());
        m.set_speeds(WheelSpeeds::new(u0, u0));
        let out = m.step(WheelSpeeds::new(u, u), dt);
        let (lo, hi) = (u.min(u0), u.max(u0));
        prop_assert!(out.right_radps >= lo - 1e-12 && out.right_radps <= hi + 1e-12);
        prop_assert!((out.right_radps - u0).abs() <= acc * dt * (1.0 + 1e-12));
    }

    #[test]
    fn same_seed_same_noise(seed in any::<u64>()) {
        let mut a = Gaussian::<f32>::from_seed(seed);
        let mut b = Gaussian::<f32>::from_seed(seed);
        let mut c = Gaussian::<f32>::from_seed(seed.wrapping_add(1));
        let (xa, xb, xc): (Vec<u32>, Vec<u32>, Vec<u32>) = (0..8)
            .map(|_| (a.sample().to_bits(), b.sample().to_bits(), c.sample().to_bits()))
            .fold((vec![], vec![], vec![]), |(mut p, mut q, mut r), (x, y, z)| {
                p.push(x);
                q.push(y);
                r.push(z);
                (p, q, r)
            });
        prop_assert_eq!(&xa, &xb);
        prop_assert_ne!(&xa, &xc);
    }
}

/// The tail bounds the docs quote (|z| ≤ 5.77 for `f32`, ≤ 8.58 for `f64`): Box–Muller's radius
/// √(−2 ln u₁) at the smallest uniform the generator draws, 2⁻²⁴ and 2⁻⁵³ (k·2⁻ᵇⁱᵗˢ with k ≥ 1),
/// is just below each.
#[test]
fn normal_tail_bounds_are_the_documented_ones() {
    let f32_max = (-2.0 * 2f32.powi(-24).ln()).sqrt();
    assert!((5.76..=5.77).contains(&f32_max), "{f32_max}");
    let f64_max = (-2.0 * 2f64.powi(-53).ln()).sqrt();
    assert!((8.57..=8.58).contains(&f64_max), "{f64_max}");
}
