use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m, l }
        kinetic = m * l^2 / 2 * dt(theta)^2;
        potential = m * g * l * cos(theta);
    }
}

fn main() {}
