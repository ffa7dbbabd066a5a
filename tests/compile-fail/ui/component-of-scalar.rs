use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m, g }
        kinetic = m / 2 * dt(theta)^2;
        potential = m * g * theta.z;
    }
}

fn main() {}
