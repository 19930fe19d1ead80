use humanvib::human_model;

human_model! {
    model Bouncer {
        parameters { k = 35 kN/m; }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { floor }

        springs { k: z1 - floor.z; }
    }
}

fn main() {}
