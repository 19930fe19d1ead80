use humanvib::human_model;

// The thesis's seated family (examples/models/thesis-seated.hvm) without the spring K8h
// that closes the torso's fore-and-aft chain when there is no backrest: in the variants
// without backrest, nothing holds the central and the upper torso fore and aft (x3 and x4
// move together, with the arms, and no spring resists).
human_model! {
    /// The thesis's seated human model (50th-percentile Indian male, 54 kg): legs, pelvis,
    /// central torso, upper torso and head on springs to the floor and the seat, moving
    /// vertically and fore-and-aft.
    pub model Seated {
        options {
            arms: lumped | pendulum;
            backrest: with | without;
            damping: undamped | damped;
        }
        variants {
            /// The thesis's 9-DOF lumped seated model with backrest (chapter 3): the arms
            /// lumped into the upper torso, printed parameters.
            #[name = "thesis-9dof"]
            Thesis9Dof(arms = lumped, backrest = with, damping = undamped);
            /// The thesis's 11-DOF multibody seated model with backrest (chapter 4): the
            /// upper torso alone, both arms hanging from it as a double pendulum (shoulder
            /// angle th1, elbow angle th2, both measured from the vertical).
            #[name = "thesis-11dof"]
            Thesis11Dof(arms = pendulum, backrest = with, damping = undamped);
            /// Seated, arms lumped into the upper torso, back on a backrest (= thesis-9dof).
            #[name = "seated-lumped-backrest"]
            SeatedLumpedBackrest(arms = lumped, backrest = with, damping = undamped);
            /// Seated, arms as a double pendulum, back on a backrest (= thesis-11dof).
            #[name = "seated-pendulum-backrest"]
            SeatedPendulumBackrest(arms = pendulum, backrest = with, damping = undamped);
            /// Seated erect without backrest, arms lumped into the upper torso; the torso's
            /// fore-and-aft chain left open (K8h removed: the mistake of this case).
            #[name = "seated-lumped-free"]
            SeatedLumpedFree(arms = lumped, backrest = without, damping = undamped);
            /// Seated erect without backrest, arms as a double pendulum; the torso's
            /// fore-and-aft chain left open (K8h removed: the mistake of this case).
            #[name = "seated-pendulum-free"]
            SeatedPendulumFree(arms = pendulum, backrest = without, damping = undamped);
            /// thesis-9dof with a damper beside every spring (stiffness-proportional, 20 %
            /// of critical damping at the fundamental vertical mode, 17.12 Hz).
            #[name = "seated-lumped-backrest-damped"]
            SeatedLumpedBackrestDamped(arms = lumped, backrest = with, damping = damped);
            /// thesis-11dof with a damper beside every spring (stiffness-proportional, 20 %
            /// of critical damping at the fundamental vertical mode, 17.12 Hz).
            #[name = "seated-pendulum-backrest-damped"]
            SeatedPendulumBackrestDamped(arms = pendulum, backrest = with, damping = damped);
            /// seated-lumped-free with a damper beside every spring.
            #[name = "seated-lumped-free-damped"]
            SeatedLumpedFreeDamped(arms = lumped, backrest = without, damping = damped);
            /// seated-pendulum-free with a damper beside every spring.
            #[name = "seated-pendulum-free-damped"]
            SeatedPendulumFreeDamped(arms = pendulum, backrest = without, damping = damped);
        }
        parameters {
            m1 = 18.13 kg;  m2 = 8.06 kg;  m3 = 9.70 kg;  m5 = 2.80 kg;
            if arms == lumped {
                m4 = 14.76 kg;
            } else {
                m4 = 10.395 kg;
                m6 = 2.092 kg;  m7 = 2.276 kg;
                l1 = 31.2 cm;   l2 = 38.9 cm;
            }
            k1v = 209.86 kN/m;   k1h = 146.91 kN/m;
            k2v = 2140.37 kN/m;  k2h = 1599.42 kN/m;
            k21 = 327.28 kN/m;   k32 = 578.66 kN/m;   k42 = 714.77 kN/m;
            k43 = 456.04 kN/m;   k34 = 1306.99 kN/m;  k54 = 261.90 kN/m;
            if backrest == with {
                k4v = 793.07 kN/m;   k4h = 2642.92 kN/m;
            }
            // c = beta k with beta = 2 zeta / omega: zeta = 0.2 at 17.12 Hz.
            if damping == damped { beta = 3.7186 ms; }
        }
        gravity 9.81 m/s^2 along -z;
        coordinates {
            z1, x1, z2, x2, z3, x3, z4, x4, z5,
            if arms == pendulum { th1: angle, th2: angle }
        }
        supports { seat, if backrest == with { backrest }, floor }
        bodies {
            legs: point(m1) at (x1, z1);
            pelvis: point(m2) at (x2, z2);
            central_torso: point(m3) at (x3, z3);
            upper_torso: point(m4) at (x4, z4);
            head: point(m5) at (0 m, z5);
            if arms == pendulum {
                upper_arms: point(m6);
                lower_arms: point(m7);
            }
        }
        joints {
            if arms == pendulum {
                shoulder: pin(th1, absolute) from upper_torso to upper_arms, centre (0 m, -l1 / 2);
                elbow: pin(th2, absolute) from upper_arms at (0 m, -l1) to lower_arms, centre (0 m, -l2 / 2);
            }
        }
        springs {
            k1v: legs.z - floor.z;
            k1h: legs.x - floor.x;
            k2v: pelvis.z - seat.z;
            k2h: pelvis.x - seat.x;
            k21: pelvis.x - legs.x;
            k32: central_torso.z - pelvis.z;
            k42: upper_torso.z - pelvis.z;
            k43: upper_torso.z - central_torso.z;
            k34: central_torso.x - upper_torso.x;
            k54: head.z - upper_torso.z;
            if backrest == with {
                k4v: upper_torso.z - backrest.z;
                k4h: upper_torso.x - backrest.x;
            }
        }
        dampers {
            if damping == damped {
                c1v: legs.z - floor.z, damping beta * k1v;
                c1h: legs.x - floor.x, damping beta * k1h;
                c2v: pelvis.z - seat.z, damping beta * k2v;
                c2h: pelvis.x - seat.x, damping beta * k2h;
                c21: pelvis.x - legs.x, damping beta * k21;
                c32: central_torso.z - pelvis.z, damping beta * k32;
                c42: upper_torso.z - pelvis.z, damping beta * k42;
                c43: upper_torso.z - central_torso.z, damping beta * k43;
                c34: central_torso.x - upper_torso.x, damping beta * k34;
                c54: head.z - upper_torso.z, damping beta * k54;
                if backrest == with {
                    c4v: upper_torso.z - backrest.z, damping beta * k4v;
                    c4h: upper_torso.x - backrest.x, damping beta * k4h;
                }
            }
        }
        outputs {
            head_z: head.z;
            pelvis_z: pelvis.z;
            upper_torso_x: upper_torso.x;
            upper_torso_z: upper_torso.z;
        }
    }
}

fn main() {}
