use humanvib::human_model;

// `a` hangs from `b` and `b` from `a`: nothing roots them.
human_model! {
    model Cycle {
        parameters { m1 = 2 kg; m2 = 3 kg; l = 30 cm; }
        gravity 9.81 m/s^2 along -z;
        coordinates { th1: angle, th2: angle }
        bodies { a: point(m1); b: point(m2); }
        joints {
            ab: pin(th1) from a to b, centre (0 m, -l);
            ba: pin(th2) from b to a, centre (0 m, -l);
        }
    }
}

fn main() {}
