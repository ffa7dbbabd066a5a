use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m, l, torque }
        kinetic = m * l^2 / 2 * dt(theta)^2;
        forces { m: torque }
    }
}

fn main() {}
