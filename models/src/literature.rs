//! Published human-body models from the literature.

use humanvib::human_model;

human_model! {
    /// Fairley and Griffin (1989), the apparent mass of the seated body in vertical
    /// vibration: one mass on a spring and a damper to the seat, natural frequency 5 Hz,
    /// damping ratio 0.475, and a second mass resting rigidly on the seat. Mass split (our
    /// choice, see docs/models.md): 45.6 kg suspended, 6.0 kg rigid (thighs and buttocks
    /// resting on the cushion); k = m (2 pi 5 Hz)^2, c = 2 zeta m omega.
    #[name = "fairley-griffin-1989"]
    pub model FairleyGriffin1989 {
        parameters {
            m_suspended = 45.6 kg;
            m_rigid = 6.0 kg;
        }
        gravity 9.81 m/s^2 along -z;
        coordinates { z }
        supports { seat }
        bodies {
            upper_body: point(m_suspended) at (0 m, z);
            seated_mass: point(m_rigid) at (seat.x, seat.z);
        }
        springs { k: upper_body.z - seat.z, stiffness m_suspended * (2 * pi * 5 Hz)^2; }
        dampers { c: upper_body.z - seat.z, damping 2 * 0.475 * m_suspended * (2 * pi * 5 Hz); }
        outputs { upper_body_z: upper_body.z; }
    }
}
