use humanvib::human_model;

// Three independent mistakes in three statements, all reported in one build: an unknown name
// in a stretch, a spring constant in the wrong unit, a length plus an angle.
human_model! {
    model ThreeMistakes {
        parameters { m1 = 70 kg; m2 = 5 kg; k1 = 35 kN/m; k2 = 2 N*m/rad; k3 = 10 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, z2, th: angle }
        supports { floor }
        bodies {
            trunk: point(m1) at (0 m, z1);
            head: point(m2) at (0 m, z2);
        }
        springs {
            k1: trunk.z - flooor.z;
            k2: head.z - trunk.z;
            k3: head.z - floor.z + th;
        }
    }
}

fn main() {}
