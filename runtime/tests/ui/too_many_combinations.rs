use humanvib::human_model;

// 4 * 4 * 4 * 5 = 320 combinations.
human_model! {
    model Cushion {
        options { a: a1 | a2 | a3 | a4; b: b1 | b2 | b3 | b4; c: c1 | c2 | c3 | c4; d: d1 | d2 | d3 | d4 | d5; }

        parameters {
            m1 = 55 kg;
            k_seat = 60 kN/m;
        }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { seat }
        bodies { body: point(m1) at (0 m, z1); }
        springs { k_seat: body.z - seat.z; }
    }
}

fn main() {}
