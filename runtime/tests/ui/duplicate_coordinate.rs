use humanvib::human_model;

human_model! {
    model TwoMasses {
        parameters { m1 = 70 kg; m2 = 10 kg; k1 = 35 kN/m; k2 = 20 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, z2, z1 }
        supports { floor }
        bodies {
            lower: point(m1) at (0 m, z1);
            upper: point(m2) at (0 m, z2);
        }
        springs {
            k1: lower.z - floor.z;
            k2: upper.z - lower.z;
        }
    }
}

fn main() {}
