use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m }
        kinetic = m / 2 * dt(theta)^2;
        outputs { tip = [sin(theta), 0, cos(theta)] * rot_z(theta) }
    }
}

fn main() {}
