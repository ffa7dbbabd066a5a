use model::lagrangian;

lagrangian! {
    pub Damped {
        coordinates { u }
        parameters {
            m > 0,
            k >= 0,
            c >= 0 = 1 - 3 / 2,
        }
        kinetic = m / 2 * dt(u)^2;
        potential = k / 2 * u^2;
        dissipation = c / 2 * dt(u)^2;
    }
}

fn main() {}
