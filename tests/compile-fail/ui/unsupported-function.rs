use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m, l, g }
        kinetic = m * l^2 / 2 * dt(theta)^2;
        potential = -m * g * l * cosh(theta);
    }
}

fn main() {}
