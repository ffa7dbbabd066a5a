use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m }
        kinetic = m / 2 * dt(theta)^2;
        potential = m * cos;
    }
}

fn main() {}
