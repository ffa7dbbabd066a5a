use model::lagrangian;

lagrangian! {
    pub Pendulum {
        coordinates { theta }
        parameters { m, l, g }
        kinetic = m * l^2 / 2 * dt(theta)^2;
        potential = m * g * l * (1 - cos(theta)) + q;
    }
}

// The failed model still defines `Pendulum`, so only the real mistake is reported.
fn main() {
    let _ = Pendulum;
}
