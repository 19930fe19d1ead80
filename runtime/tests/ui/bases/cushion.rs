use humanvib::human_model;

human_model! {
    model Cushion {
        options { cushion: foam | gel; }
        variants { SeatFoam(cushion = foam); }
        parameters {
            m1 = 55 kg;
            if cushion == foam { k_seat = 60 kN/m; } else { k_seat = 40 kN/m; }
        }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1 }
        supports { seat }
        bodies { body: point(m1) at (0 m, z1); }
        springs { k_seat: body.z - seat.z; }
    }
}

fn main() {}
