use model::lagrangian;

lagrangian! {
    pub Damped {
        coordinates { u }
        parameters {
            m > 0,
            k >= 0 = 2 * m,
            c >= 0 = 0,
        }
        kinetic = m / 2 * dt(u)^2;
        potential = k / 2 * u^2;
        dissipation = c / 2 * dt(u)^2;
    }
}

fn main() {}
