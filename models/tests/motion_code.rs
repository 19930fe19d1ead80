//! The straight-line equations of motion (`Params::motion_into`, generated) and the
//! interpreted ones (`humanvib_engine::motion_code`, from the model files) against Lagrange's
//! equations by second-order dual numbers (`humanvib_core::motion::motion` over the
//! generated energy code), at random states off equilibrium with rates and support motion,
//! for every built-in model; and against closed forms derived by hand for a pendulum on a
//! moving pivot and a cart carrying a double pendulum.

#[path = "../../macros/engine/tests/support/parts.rs"]
mod parts;
#[path = "../../macros/engine/tests/support/random.rs"]
mod random;

use humanvib::human_model;
use humanvib_core::motion::motion;
use humanvib_core::{Energies, State};
use humanvib_engine::compile_text;
use humanvib_engine::motion_code::motion_code;
use humanvib_models::{literature, standing, thesis};
use nalgebra::{DMatrix, DVector};
use parts::{Parts, view};
use random::Xorshift;

/// Off equilibrium: the operating point moved by up to 0.1 (m or rad), rates up to 1.5,
/// support displacements 2 cm, their rates 0.5 m/s, their accelerations 3 m/s^2.
fn random_state(q0: &[f64], s: usize, r: &mut Xorshift) -> Parts {
    let q = q0.iter().map(|q| q + 0.1 * r.signed()).collect();
    [
        q,
        r.signed_vec(q0.len(), 1.5),
        r.signed_vec(s, 0.02),
        r.signed_vec(s, 0.5),
        r.signed_vec(s, 3.0),
    ]
}

/// A random state of the cart with a double pendulum: the cart within 0.3 m, the angles
/// within 2 rad, then [`random_state`] about them.
fn cart_state(r: &mut Xorshift) -> Parts {
    let q0 = [0.3 * r.signed(), 2.0 * r.signed(), 2.0 * r.signed()];
    random_state(&q0, 2, r)
}

/// The generated equations of motion of the cart with a double pendulum at `x`: `M` and `f`.
fn cart_motion(p: &CartPendulumParams, x: &Parts) -> (DMatrix<f64>, DVector<f64>) {
    let (mut mass, mut force) = (DMatrix::zeros(3, 3), DVector::zeros(3));
    p.motion_into(&view(x), &mut mass, &mut force)
        .expect("a valid state");
    (mass, force)
}

/// Entry by entry within `rel` of the largest entry of `want`.
fn close(what: &str, got: &[f64], want: &[f64], rel: f64) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    let largest = want.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!((g - w).abs() <= rel * largest, "{what}[{i}]: {g} vs {w}");
    }
}

/// The model file's text by the model's public name.
fn file_text(name: &str) -> &'static str {
    match name {
        "standing-15seg" | "standing-15seg-planar" => {
            include_str!("../../examples/models/standing-15seg.hvm")
        }
        "fairley-griffin-1989" => include_str!("../../examples/models/fairley-griffin-1989.hvm"),
        _ => include_str!("../../examples/models/thesis-seated.hvm"),
    }
}

/// Generated and interpreted M and f of the built-in model `$params` against the dual
/// numbers, at random states.
macro_rules! check_builtin {
    ($($m:ident :: $ty:ident => $params:ident),* $(,)?) => {$(
        {
            let info = &$m::$ty::INFO;
            let p = $m::$params::default();
            let family = compile_text(file_text(&info.name)).expect("the model file compiles");
            let member = family.members.iter().find(|m| m.model.name == info.name).expect("in the file");
            let code = motion_code(&member.model).expect("within the budget");
            let values: Vec<f64> = p.values().iter().map(|v| v.1).collect();
            let n = info.dof();
            let (mut mass, mut force) = (DMatrix::zeros(n, n), DVector::zeros(n));
            let (mut im, mut imf) = (DMatrix::zeros(n, n), DVector::zeros(n));
            let mut r = Xorshift(0x9e37_79b9_7f4a_7c15);
            for _ in 0..5 {
                let x = random_state(&info.operating_point, info.support_vars(), &mut r);
                let want = motion(&p, &view(&x));
                p.motion_into(&view(&x), &mut mass, &mut force).expect("a valid state");
                code.evaluate(&values, &view(&x), &mut im, &mut imf).expect("lengths match");
                for (how, m, f) in [("generated", &mass, &force), ("interpreted", &im, &imf)] {
                    close(&format!("{} {how} M", info.name), m.as_slice(), want.mass.as_slice(), 1e-12);
                    close(&format!("{} {how} f", info.name), f.as_slice(), want.force.as_slice(), 1e-12);
                }
                assert_eq!(p.motion(&view(&x)).expect("valid"), humanvib::motion::Motion { mass: mass.clone(), force: force.clone() });
            }
        }
    )*};
}

#[test]
fn generated_and_interpreted_equations_of_motion_are_lagranges_for_every_builtin_model() {
    // Named here rather than through `builtin()`, whose `dyn Model` has no parameters.
    check_builtin!(
        thesis::Thesis9Dof => Thesis9DofParams,
        thesis::Thesis11Dof => Thesis11DofParams,
        thesis::SeatedLumpedBackrest => SeatedLumpedBackrestParams,
        thesis::SeatedPendulumBackrest => SeatedPendulumBackrestParams,
        thesis::SeatedLumpedFree => SeatedLumpedFreeParams,
        thesis::SeatedPendulumFree => SeatedPendulumFreeParams,
        thesis::SeatedLumpedBackrestDamped => SeatedLumpedBackrestDampedParams,
        thesis::SeatedPendulumBackrestDamped => SeatedPendulumBackrestDampedParams,
        thesis::SeatedLumpedFreeDamped => SeatedLumpedFreeDampedParams,
        thesis::SeatedPendulumFreeDamped => SeatedPendulumFreeDampedParams,
        standing::Standing15Seg => Standing15SegParams,
        standing::Standing15SegPlanar => Standing15SegPlanarParams,
        literature::FairleyGriffin1989 => FairleyGriffin1989Params,
    );
    assert_eq!(
        humanvib_models::builtin().len(),
        13,
        "a built-in model is missing here"
    );
}

human_model! {
    /// A pendulum on a pivot that moves, a torsional spring and damper on its angle.
    model MovingPivot {
        parameters { m = 2 kg; l = 0.5 m; k = 3 N*m/rad; c = 0.4 N*m*s/rad; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th: angle }
        supports { pivot }
        bodies { bob: point(m); }
        joints { j: pin(th) from pivot to bob, centre (0 m, -l); }
        springs { k: th; }
        dampers { c: th; }
    }
}

#[test]
fn a_pendulum_on_a_moving_pivot_follows_its_closed_form() {
    // The bob at r = (u_x + l sin th, u_z - l cos th), so
    // T = 1/2 m ((u_x' + l cos th th')^2 + (u_z' + l sin th th')^2),
    // V = m g (u_z - l cos th) + 1/2 k th^2, D = 1/2 c th'^2. Lagrange's equation for th:
    // d/dt dT/dth' = m l^2 th'' + m l (u_x'' cos th + u_z'' sin th)
    //                - m l th' (u_x' sin th - u_z' cos th),
    // dT/dth = -m l th' (u_x' sin th - u_z' cos th), so the velocity products cancel and
    // m l^2 th'' = -m l ((g + u_z'') sin th + u_x'' cos th) - k th - c th'.
    let p = MovingPivotParams::default();
    let (m, l, k, c, g) = (p.m, p.l, p.k, p.c, 9.81);
    let mut r = Xorshift(11);
    let (mut mass, mut force) = (DMatrix::zeros(1, 1), DVector::zeros(1));
    for _ in 0..8 {
        let x = random_state(&[2.0 * r.signed()], 2, &mut r);
        p.motion_into(&view(&x), &mut mass, &mut force)
            .expect("a valid state");
        let (th, thd, udd) = (x[0][0], x[1][0], &x[4]);
        let f = -m * l * ((g + udd[1]) * th.sin() + udd[0] * th.cos()) - k * th - c * thd;
        close("M", mass.as_slice(), &[m * l * l], 1e-14);
        close("f", force.as_slice(), &[f], 1e-13);
    }
}

human_model! {
    /// A cart on a spring and damper to a moving rail, a double pendulum hanging from it.
    model CartPendulum {
        parameters {
            mc = 5 kg; m1 = 1.5 kg; m2 = 0.8 kg; l1 = 0.6 m; l2 = 0.4 m;
            k = 200 N/m; c = 7 N*s/m;
        }
        gravity 9.81 m/s^2 along -z;
        coordinates { x, a: angle, b: angle }
        supports { rail }
        bodies { cart: point(mc) at (x, 0 m); bob1: point(m1); bob2: point(m2); }
        joints {
            upper: pin(a, absolute) from cart to bob1, centre (0 m, -l1);
            lower: pin(b, absolute) from bob1 at (0 m, -l1) to bob2, centre (0 m, -l2);
        }
        springs { k: cart.x - rail.x; }
        dampers { c: cart.x - rail.x; }
    }
}

#[test]
fn a_cart_with_a_double_pendulum_follows_its_closed_form() {
    // Bobs at r1 = (x + l1 sin a, -l1 cos a), r2 = r1 + (l2 sin b, -l2 cos b):
    // T = 1/2 (mc + m1 + m2) x'^2 + (m1 + m2) l1 cos a x' a' + m2 l2 cos b x' b'
    //     + 1/2 (m1 + m2) l1^2 a'^2 + 1/2 m2 l2^2 b'^2 + m2 l1 l2 cos(a - b) a' b',
    // V = -(m1 + m2) g l1 cos a - m2 g l2 cos b + 1/2 k (x - u_x)^2,
    // D = 1/2 c (x' - u_x')^2. M is T's matrix of rates; Lagrange's equations give
    // f_x = (m1 + m2) l1 sin a a'^2 + m2 l2 sin b b'^2 - k (x - u_x) - c (x' - u_x'),
    // f_a = -m2 l1 l2 sin(a - b) b'^2 - (m1 + m2) g l1 sin a,
    // f_b = m2 l1 l2 sin(a - b) a'^2 - m2 g l2 sin b.
    let p = CartPendulumParams::default();
    let (mc, m1, m2, l1, l2, k, c, g) = (p.mc, p.m1, p.m2, p.l1, p.l2, p.k, p.c, 9.81);
    let mut r = Xorshift(5);
    for _ in 0..8 {
        let x = cart_state(&mut r);
        let (mass, force) = cart_motion(&p, &x);
        let ([xc, a, b], [xd, ad, bd]) = ([x[0][0], x[0][1], x[0][2]], [x[1][0], x[1][1], x[1][2]]);
        let (ux, uxd) = (x[2][0], x[3][0]);
        let (mab, mxa, mxb) = (
            m2 * l1 * l2 * (a - b).cos(),
            (m1 + m2) * l1 * a.cos(),
            m2 * l2 * b.cos(),
        );
        #[rustfmt::skip]
        let want_m = [
            mc + m1 + m2, mxa, mxb,
            mxa, (m1 + m2) * l1 * l1, mab,
            mxb, mab, m2 * l2 * l2,
        ];
        let s = m2 * l1 * l2 * (a - b).sin();
        let want_f = [
            (m1 + m2) * l1 * a.sin() * ad * ad + m2 * l2 * b.sin() * bd * bd
                - k * (xc - ux)
                - c * (xd - uxd),
            -s * bd * bd - (m1 + m2) * g * l1 * a.sin(),
            s * ad * ad - m2 * g * l2 * b.sin(),
        ];
        close("M", mass.as_slice(), &want_m, 1e-14);
        close("f", force.as_slice(), &want_f, 1e-13);
    }
}

mod over_budget {
    humanvib::human_model!(file = "tests/data/chain-40.hvm");
}

/// The energies of `e` at the state `x`, as plain numbers.
struct Plain<'a, E>(&'a E);

impl<E: Energies> Plain<'_, E> {
    fn kinetic(&self, q: &[f64], qd: &[f64], u: &[f64], ud: &[f64]) -> f64 {
        self.0.kinetic(&State { q, qd, u, ud })
    }
    fn dissipation(&self, q: &[f64], qd: &[f64], u: &[f64], ud: &[f64]) -> f64 {
        self.0.dissipation(&State { q, qd, u, ud })
    }
    fn potential(&self, q: &[f64], u: &[f64]) -> f64 {
        let springs: f64 = (self.0.spring_constants().iter())
            .zip(self.0.stretches(q, u))
            .map(|(k, s)| 0.5 * k * s * s)
            .sum();
        self.0.gravity(q, u) + springs
    }
}

/// `x` with `h` added to entry `i`.
fn moved(x: &[f64], i: usize, h: f64) -> Vec<f64> {
    let mut y = x.to_vec();
    y[i] += h;
    y
}

/// `x + h d`, entry by entry.
fn along(x: &[f64], d: &[f64], h: f64) -> Vec<f64> {
    x.iter().zip(d).map(|(x, d)| x + h * d).collect()
}

/// M and f of Lagrange's equations by central differences of the energies at `x`, a
/// second method beside the dual numbers. T and D are quadratic in the rates, so their
/// rate derivatives are exact by central differences of any step (here 1); the position
/// derivatives take a step of 1e-5. With p_i = dT/dq'_i, f = dT/dq - dp/dt|_{q''=0} - dV/dq
/// - dD/dq', where dp/dt|_{q''=0} is p's derivative along (q', u', u'') in (q, u, u').
fn lagrange_by_differences<E: Energies>(e: &E, x: &Parts) -> (DMatrix<f64>, DVector<f64>) {
    let e = Plain(e);
    let [q, qd, u, ud, udd] = x;
    let n = q.len();
    let (rate, position) = (1.0, 1e-5);
    let p = |i: usize, q: &[f64], qd: &[f64], u: &[f64], ud: &[f64]| {
        (e.kinetic(q, &moved(qd, i, rate), u, ud) - e.kinetic(q, &moved(qd, i, -rate), u, ud))
            / (2.0 * rate)
    };
    let mass = DMatrix::from_fn(n, n, |i, j| {
        (p(i, q, &moved(qd, j, rate), u, ud) - p(i, q, &moved(qd, j, -rate), u, ud)) / (2.0 * rate)
    });
    let force = DVector::from_fn(n, |i, _| {
        let h = position;
        let dt_dq = (e.kinetic(&moved(q, i, h), qd, u, ud)
            - e.kinetic(&moved(q, i, -h), qd, u, ud))
            / (2.0 * h);
        let dp_dt = (p(
            i,
            &along(q, qd, h),
            qd,
            &along(u, ud, h),
            &along(ud, udd, h),
        ) - p(
            i,
            &along(q, qd, -h),
            qd,
            &along(u, ud, -h),
            &along(ud, udd, -h),
        )) / (2.0 * h);
        let dv_dq =
            (e.potential(&moved(q, i, h), u) - e.potential(&moved(q, i, -h), u)) / (2.0 * h);
        let dd_dqd = (e.dissipation(q, &moved(qd, i, rate), u, ud)
            - e.dissipation(q, &moved(qd, i, -rate), u, ud))
            / (2.0 * rate);
        dt_dq - dp_dt - dv_dq - dd_dqd
    });
    (mass, force)
}

#[test]
fn central_differences_of_the_energies_give_the_closed_forms_equations() {
    // The second method itself, on the cart with a double pendulum, where the hand-derived
    // equations are the truth.
    let p = CartPendulumParams::default();
    let mut r = Xorshift(5);
    for _ in 0..4 {
        let x = cart_state(&mut r);
        let (mass, force) = cart_motion(&p, &x);
        let (m, f) = lagrange_by_differences(&p, &x);
        close("M", m.as_slice(), mass.as_slice(), 1e-14);
        close("f", f.as_slice(), force.as_slice(), 1e-10);
    }
}

#[test]
fn a_model_past_the_budget_falls_back_to_the_dual_numbers_and_keeps_lagranges_equations() {
    let text = include_str!("data/chain-40.hvm");
    let family = compile_text(text).expect("the chain compiles");
    assert!(
        motion_code(&family.members[0].model).is_none(),
        "past the budget"
    );
    let p = over_budget::Chain40Params::default();
    let info = &over_budget::Chain40::INFO;
    let mut r = Xorshift(3);
    for _ in 0..2 {
        let x = random_state(&info.operating_point, info.support_vars(), &mut r);
        // Buffers of the wrong shape are replaced.
        let (mut mass, mut force) = (DMatrix::zeros(2, 3), DVector::zeros(0));
        p.motion_into(&view(&x), &mut mass, &mut force)
            .expect("a valid state");
        let (m, f) = lagrange_by_differences(&p, &x);
        // Measured: 1.0e-15 and 7.1e-10.
        close("chain-40 M", mass.as_slice(), m.as_slice(), 1e-14);
        close("chain-40 f", force.as_slice(), f.as_slice(), 5e-9);
    }
}
