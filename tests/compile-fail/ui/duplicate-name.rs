use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m, l, theta }
        kinetic = m * l^2 / 2 * dt(theta)^2;
    }
}

fn main() {}
