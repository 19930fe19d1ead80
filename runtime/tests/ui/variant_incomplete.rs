use humanvib::human_model;

// `SeatFoam` chooses the cushion but not the backrest.
human_model! {
    model Seat {
        options { cushion: foam | gel; backrest: with | without; }
        variants { SeatFoam(cushion = foam); }
        parameters {
            m1 = 55 kg;
            if cushion == foam { k_seat = 60 kN/m; } else { k_seat = 40 kN/m; }
            if backrest == with { k_back = 20 kN/m; }
        }
        gravity 9.81 m/s^2 along -z;
        coordinates { z1, x1 }
        supports { seat }
        bodies { body: point(m1) at (x1, z1); }
        springs {
            k_seat: body.z - seat.z;
            if backrest == with { k_back: body.x - seat.x; }
        }
        allow free_modes;
    }
}

fn main() {}
