//! The kinematics the engine generates, against closed forms derived here by hand.
//!
//! Each model is declared with `human_model!`, and its compile-time matrices (`MASS`,
//! `STIFFNESS`, the support-coupling blocks `SUPPORT_MASS` and `SUPPORT_STIFFNESS`, the static
//! `SPRING_FORCES`) are compared with the matrices derived in the comments from T, V and the
//! positions written out by hand: a compound pendulum, a pendulum held at 30 degrees by a
//! torsional spring, a diagonal spring off the vertical (with and without the weight it
//! carries), relative and absolute double pendulums, an inclined slider with its support
//! coupling, and a spring whose stiffness exists only away from zero. For small motions
//! about the operating point q0, M = d2T/dq'dq' and K = d2V/dqdq at q0, with V the gravity
//! potential plus 1/2 k (s - s0)^2 per spring and, for a spring that carries a static force
//! f, the geometric stiffness f d2s/dq2 (docs/language.md, "springs").

use humanvib::human_model;
use nalgebra::SMatrix;

const G: f64 = 9.81;

/// Every entry of `got` equals `want` to 1e-12 of the largest entry of `want`.
#[track_caller]
fn assert_matrix<const R: usize, const C: usize>(
    what: &str,
    got: &SMatrix<f64, R, C>,
    want: [[f64; C]; R],
) {
    let scale = want
        .iter()
        .flatten()
        .fold(0.0f64, |a, b| a.max(b.abs()))
        .max(1e-300);
    for i in 0..R {
        for j in 0..C {
            assert!(
                (got[(i, j)] - want[i][j]).abs() <= 1e-12 * scale,
                "{what}[({i}, {j})] = {}, by hand {}\n{got}",
                got[(i, j)],
                want[i][j]
            );
        }
    }
}

#[track_caller]
fn assert_close(what: &str, got: f64, want: f64) {
    assert!(
        (got - want).abs() <= 1e-12 * want.abs().max(1.0),
        "{what} = {got}, by hand {want}"
    );
}

// ---- A compound pendulum ----

human_model! {
    /// A uniform bar of length l hanging from a pin at its end.
    model CompoundPendulum {
        parameters { m_b = 3 kg; l_b = 80 cm; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th: angle }
        supports { frame }
        bodies { bar: rigid(m_b, m_b * l_b^2 / 12); }
        joints { pivot: pin(th) from frame to bar, centre (0 m, -l_b / 2); }
    }
}

/// Centre r = u + (l/2)(sin th, -cos th), angle th, I = m l^2 / 12 about the centre.
/// T = 1/2 m |u' + (l/2)(cos th, sin th) th'|^2 + 1/2 I th'^2, V = m g (u_z - (l/2) cos th).
/// At th = 0: M = m l^2/4 + m l^2/12 = m l^2/3 (the bar's inertia about its end),
/// K = m g l/2; the frame's x motion drags the bar: d2T/dth' du_x' = m l/2, d2T/dth' du_z' = 0;
/// d2T/du'du' = m I2; V has no th-u cross term (u_z enters linearly), so Ku = 0.
#[test]
fn compound_pendulum() {
    let (m, l) = (3.0, 0.8);
    assert_matrix("M", &CompoundPendulum::MASS, [[m * l * l / 3.0]]);
    assert_matrix("K", &CompoundPendulum::STIFFNESS, [[m * G * l / 2.0]]);
    assert_matrix("Mu", &CompoundPendulum::SUPPORT_MASS, [[m * l / 2.0, 0.0]]);
    assert_matrix(
        "Muu",
        &CompoundPendulum::SUPPORT_MASS_UU,
        [[m, 0.0], [0.0, m]],
    );
    assert_matrix("Ku", &CompoundPendulum::SUPPORT_STIFFNESS, [[0.0, 0.0]]);
    // omega^2 = K / M = 3 g / (2 l), the textbook bar pendulum.
    let w2 = CompoundPendulum::STIFFNESS[(0, 0)] / CompoundPendulum::MASS[(0, 0)];
    assert_close("omega^2", w2, 1.5 * G / l);
}

// ---- A pendulum held at 30 degrees: an operating point away from zero ----

human_model! {
    /// A bar held 30 degrees forward by a torsional spring at its pin.
    model HeldBar {
        parameters { m_b = 3 kg; l_b = 80 cm; k_t = 40 N*m/rad; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th: angle }
        supports { frame }
        bodies { bar: rigid(m_b, m_b * l_b^2 / 12); }
        joints { pivot: pin(th) from frame to bar, centre (0 m, -l_b / 2); }
        // Its natural angle lies beyond 30 degrees by the load it carries there.
        springs { k_t: bar.angle - 30 deg - m_b * g * l_b / 2 * sin(30 deg) / k_t; }
        operating_point { th = 30 deg; }
    }
}

/// At th0 = 30 deg the weight pulls back with dV_g/dth = m g (l/2) sin th0, so the spring,
/// whose natural angle is written to carry it, holds f = -m g (l/2) sin th0 (negative: it
/// pushes forward). Its stretch th is linear, so it adds no geometric stiffness:
/// K = k_t + d2V_g/dth2 = k_t + m g (l/2) cos th0; M = m l^2/3 whatever the angle.
/// The frame's motion: r' = u' + (l/2)(cos th, sin th) th', so
/// d2T/dth' du' = m (l/2)(cos th0, sin th0).
#[test]
fn pendulum_held_at_30_degrees_by_a_torsional_spring() {
    let (m, l, k) = (3.0, 0.8, 40.0);
    let th0 = 30f64.to_radians();
    assert_close("operating point", HeldBar::OPERATING_POINT[0], th0);
    assert_close(
        "spring force",
        HeldBar::SPRING_FORCES[0],
        -m * G * l / 2.0 * th0.sin(),
    );
    assert_matrix("M", &HeldBar::MASS, [[m * l * l / 3.0]]);
    assert_matrix(
        "K",
        &HeldBar::STIFFNESS,
        [[k + m * G * l / 2.0 * th0.cos()]],
    );
    assert_matrix(
        "Mu",
        &HeldBar::SUPPORT_MASS,
        [[m * l / 2.0 * th0.cos(), m * l / 2.0 * th0.sin()]],
    );
    assert_matrix("Ku", &HeldBar::SUPPORT_STIFFNESS, [[0.0, 0.0]]);
    // The operating point is an equilibrium: the spring's torque balances gravity's, to
    // rounding on their scale.
    assert!(HeldBar::GRADIENT[0].abs() <= 1e-12 * m * G * l / 2.0);
}

// ---- A diagonal spring off the vertical ----

human_model! {
    /// A mass on a strut leaning 25 degrees off the vertical, held sideways by a spring to
    /// a wall; no gravity.
    model Strut {
        parameters { m_b = 2 kg; l_s = 50 cm; a = 25 deg; k_s = 8 kN/m; k_w = 3 kN/m; }
        coordinates { x1, z1 }
        supports { seat, wall }
        bodies { b: point(m_b) at (l_s * sin(a) + x1, l_s * cos(a) + z1); }
        springs {
            k_s: sqrt((b.x - seat.x)^2 + (b.z - seat.z)^2) - l_s;
            k_w: b.x - wall.x - l_s * sin(a);
        }
    }
}

/// The strut's stretch is its length s = |r - u_seat|, with unit vector n = (sin a, cos a) at
/// rest: ds/dq = n, ds/du_seat = -n. Without gravity nothing is tensioned, so
/// K = k_s n n^T + k_w e_x e_x^T: lateral stiffness k_s sin^2 a + k_w, vertical k_s cos^2 a,
/// coupling k_s sin a cos a; Ku = -k_s n n^T on (seat.x, seat.z), -k_w e_x on wall.x.
#[test]
fn diagonal_spring_off_the_vertical() {
    let (m, a, ks, kw) = (2.0, 25f64.to_radians(), 8000.0, 3000.0);
    let (s, c) = a.sin_cos();
    assert_matrix("M", &Strut::MASS, [[m, 0.0], [0.0, m]]);
    assert_matrix(
        "K",
        &Strut::STIFFNESS,
        [[ks * s * s + kw, ks * s * c], [ks * s * c, ks * c * c]],
    );
    assert_matrix(
        "Ku",
        &Strut::SUPPORT_STIFFNESS,
        [
            [-ks * s * s, -ks * s * c, -kw, 0.0],
            [-ks * s * c, -ks * c * c, 0.0, 0.0],
        ],
    );
    assert_close("strut force", Strut::SPRING_FORCES[0], 0.0);
    assert_close("wall force", Strut::SPRING_FORCES[1], 0.0);
}

human_model! {
    /// The strut carrying the mass's weight.
    model LoadedStrut {
        parameters { m_b = 2 kg; l_s = 50 cm; a = 25 deg; k_s = 8 kN/m; k_w = 3 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { x1, z1 }
        supports { seat, wall }
        bodies { b: point(m_b) at (l_s * sin(a) + x1, l_s * cos(a) + z1); }
        // Natural lengths written so that the springs carry the weight where it is
        // declared: the strut compressed by m g / (k_s cos a) there, the wall spring
        // stretched by m g tan a / k_w.
        springs {
            k_s: sqrt((b.x - seat.x)^2 + (b.z - seat.z)^2) - l_s - m_b * g / cos(a) / k_s;
            k_w: b.x - wall.x - l_s * sin(a) + m_b * g * tan(a) / k_w;
        }
        operating_point { x1 = 0 m; z1 = 0 m; }
    }
}

/// With gravity the mass's weight (0, -m g) is carried by the strut's force f_s along n
/// (tension positive: the strut pulls the mass by -f_s n) and the wall spring's f_w along
/// e_x: f_s n + f_w e_x = (0, -m g), so f_s = -m g / cos a (in compression) and
/// f_w = -f_s sin a = m g tan a. The strut's stretch is curved: d2s/dq2 = (I - n n^T) / l
/// = t t^T / l with t = (cos a, -sin a), which adds f_s t t^T / l to K (a compressed strut
/// softens sideways). The wall spring's stretch is linear; gravity's potential is linear.
#[test]
fn diagonal_spring_carrying_a_weight_adds_its_geometric_stiffness() {
    let (m, l, a, ks, kw) = (2.0, 0.5, 25f64.to_radians(), 8000.0, 3000.0);
    let (s, c) = a.sin_cos();
    let fs = -m * G / c;
    let fw = m * G * s / c;
    assert_close("strut force", LoadedStrut::SPRING_FORCES[0], fs);
    assert_close("wall force", LoadedStrut::SPRING_FORCES[1], fw);
    let g = fs / l;
    assert_matrix(
        "K",
        &LoadedStrut::STIFFNESS,
        [
            [ks * s * s + kw + g * c * c, ks * s * c - g * s * c],
            [ks * s * c - g * s * c, ks * c * c + g * s * s],
        ],
    );
    // The seat's coordinates enter the strut's stretch with the opposite sign, so their
    // coupling is the negative of the strut's part of K, the geometric part included.
    assert_matrix(
        "Ku",
        &LoadedStrut::SUPPORT_STIFFNESS,
        [
            [
                -(ks * s * s + g * c * c),
                -(ks * s * c - g * s * c),
                -kw,
                0.0,
            ],
            [
                -(ks * s * c - g * s * c),
                -(ks * c * c + g * s * s),
                0.0,
                0.0,
            ],
        ],
    );
}

// ---- Double pendulums ----

human_model! {
    /// A point mass, then a bar hanging from it, both angles measured from the vertical.
    model AbsoluteDouble {
        parameters { m1 = 2 kg; m2 = 1.5 kg; i2 = 0.02 kg*m^2; l1 = 30 cm; c2 = 12 cm; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th1: angle, th2: angle }
        supports { frame }
        bodies { upper: point(m1); lower: rigid(m2, i2); }
        joints {
            shoulder: pin(th1, absolute) from frame to upper, centre (0 m, -l1);
            elbow: pin(th2, absolute) from upper at (0 m, -l1) to lower, centre (0 m, -c2);
        }
    }
}

human_model! {
    /// The same pendulum with the elbow's angle measured from the upper link.
    model RelativeDouble {
        parameters { m1 = 2 kg; m2 = 1.5 kg; i2 = 0.02 kg*m^2; l1 = 30 cm; c2 = 12 cm; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th1: angle, th2: angle }
        supports { frame }
        bodies { upper: point(m1); lower: rigid(m2, i2); }
        joints {
            shoulder: pin(th1) from frame to upper, centre (0 m, -l1);
            elbow: pin(th2) from upper at (0 m, -l1) to lower, centre (0 m, -c2);
        }
    }
}

/// The parameters of both double pendulums and, in absolute angles phi1, phi2, their
/// matrices at rest. r1 = l1 (sin phi1, -cos phi1), r2 = r1 + c2 (sin phi2, -cos phi2),
/// lower angle phi2: T = 1/2 m1 l1^2 phi1'^2 + 1/2 m2 |r2'|^2 + 1/2 i2 phi2'^2 with
/// |r2'|^2 = l1^2 phi1'^2 + 2 l1 c2 cos(phi1 - phi2) phi1' phi2' + c2^2 phi2'^2, and
/// V = -(m1 + m2) g l1 cos phi1 - m2 g c2 cos phi2. At rest:
/// M = [[(m1 + m2) l1^2, m2 l1 c2], [m2 l1 c2, m2 c2^2 + i2]],
/// K = diag((m1 + m2) g l1, m2 g c2).
fn absolute_double() -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
    let (m1, m2, i2, l1, c2) = (2.0, 1.5, 0.02, 0.3, 0.12);
    let mass = [
        [(m1 + m2) * l1 * l1, m2 * l1 * c2],
        [m2 * l1 * c2, m2 * c2 * c2 + i2],
    ];
    let stiffness = [[(m1 + m2) * G * l1, 0.0], [0.0, m2 * G * c2]];
    (mass, stiffness)
}

#[test]
fn absolute_double_pendulum() {
    let (mass, stiffness) = absolute_double();
    assert_matrix("M", &AbsoluteDouble::MASS, mass);
    assert_matrix("K", &AbsoluteDouble::STIFFNESS, stiffness);
    // The frame's x motion: r1' and r2' each gain u_x', so d2T/dphi' du_x' is the
    // first column of the horizontal momenta: (m1 + m2) l1 for phi1, m2 c2 for phi2.
    let (m1, m2, l1, c2) = (2.0, 1.5, 0.3, 0.12);
    assert_matrix(
        "Mu",
        &AbsoluteDouble::SUPPORT_MASS,
        [[(m1 + m2) * l1, 0.0], [m2 * c2, 0.0]],
    );
}

/// With the elbow relative, phi = P q with P = [[1, 0], [1, 1]] (phi1 = th1,
/// phi2 = th1 + th2), so M_rel = P^T M P = [[A + 2B + C, B + C], [B + C, C]] and
/// K_rel = P^T K P = [[K1 + K2, K2], [K2, K2]], written out from the absolute entries.
#[test]
fn relative_double_pendulum() {
    let ([[a, b], [_, c]], [[k1, _], [_, k2]]) = absolute_double();
    assert_matrix(
        "M",
        &RelativeDouble::MASS,
        [[a + 2.0 * b + c, b + c], [b + c, c]],
    );
    assert_matrix("K", &RelativeDouble::STIFFNESS, [[k1 + k2, k2], [k2, k2]]);
}

// ---- An inclined slider and its support coupling ----

human_model! {
    /// A mass on a rail rising at 3:4 from a moving seat, held along the rail by a spring
    /// and sideways to the floor by another.
    model InclinedSlider {
        parameters { m_b = 4 kg; h = 50 cm; k_r = 2 kN/m; k_f = 500 N/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { s }
        supports { seat, floor }
        bodies { b: point(m_b); }
        joints { rail: slider(s) from seat at (0 m, h) along (3, 4) to b; }
        springs {
            k_r: s;
            k_f: b.x - floor.x;
        }
    }
}

/// The rail's unit direction is d = (3, 4)/5 = (0.6, 0.8) and r = u_seat + (0, h) + s d.
/// T = 1/2 m |u_seat' + s' d|^2: M = m, d2T/ds' du_seat' = m d^T, d2T/du'du' = m on the
/// seat's two variables (the floor carries no mass). Springs: the rail's stretch s, the
/// floor's b.x - floor.x = seat.x + s d_x - floor.x, both linear, so
/// K = k_r + k_f d_x^2 and Ku = k_f d_x (1, 0, -1, 0) on (seat.x, seat.z, floor.x, floor.z).
/// Gravity's dV/ds = m g d_z settles the mass by ds = -m g d_z / K, which puts
/// k_r ds in the rail's spring and k_f d_x ds in the floor's.
#[test]
fn inclined_slider_and_its_support_coupling() {
    let (m, kr, kf) = (4.0, 2000.0, 500.0);
    let (dx, dz) = (0.6, 0.8);
    let k = kr + kf * dx * dx;
    assert_matrix("M", &InclinedSlider::MASS, [[m]]);
    assert_matrix("K", &InclinedSlider::STIFFNESS, [[k]]);
    assert_matrix(
        "Mu",
        &InclinedSlider::SUPPORT_MASS,
        [[m * dx, m * dz, 0.0, 0.0]],
    );
    assert_matrix(
        "Muu",
        &InclinedSlider::SUPPORT_MASS_UU,
        [
            [m, 0.0, 0.0, 0.0],
            [0.0, m, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 0.0],
        ],
    );
    assert_matrix(
        "Ku",
        &InclinedSlider::SUPPORT_STIFFNESS,
        [[kf * dx, 0.0, -kf * dx, 0.0]],
    );
    let ds = -m * G * dz / k;
    assert_close("rail force", InclinedSlider::SPRING_FORCES[0], kr * ds);
    assert_close(
        "floor force",
        InclinedSlider::SPRING_FORCES[1],
        kf * dx * ds,
    );
}

// ---- A stiffness that exists only away from zero ----

human_model! {
    /// A mass sliding sideways on a frictionless floor, tied to an anchor below it by an
    /// elastic cord; linearized 20 cm to the side.
    model Cord {
        parameters { m_b = 1 kg; h = 40 cm; k_c = 1 kN/m; }
        coordinates { x1 }
        supports { seat }
        bodies { b: point(m_b) at (x1, 0 m); }
        // Unstressed at the operating point: its natural length is the length there.
        springs { k_c: sqrt((b.x - seat.x)^2 + (b.z - seat.z + h)^2) - sqrt((20 cm)^2 + h^2); }
        operating_point { x1 = 20 cm; }
    }
}

/// The cord's length is s = sqrt((x1 - u_x)^2 + (h - u_z)^2), L = sqrt(x0^2 + h^2) at the
/// operating point x0: ds/dx1 = x0 / L, ds/du = -(x0, h) / L. Nothing is tensioned (no
/// gravity), so K = k (x0/L)^2 (zero at x0 = 0, where the cord is vertical) and
/// Ku = -k (x0/L)(x0, h)/L.
#[test]
fn operating_point_away_from_zero_gives_the_cords_sideways_stiffness() {
    let (k, h, x0) = (1000.0, 0.4, 0.2);
    let l2 = x0 * x0 + h * h;
    assert_close("operating point", Cord::OPERATING_POINT[0], x0);
    assert_matrix("K", &Cord::STIFFNESS, [[k * x0 * x0 / l2]]);
    assert_matrix(
        "Ku",
        &Cord::SUPPORT_STIFFNESS,
        [[-k * x0 * x0 / l2, -k * x0 * h / l2]],
    );
    assert_matrix("M", &Cord::MASS, [[1.0]]);
}
