use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { m, k = exp(1000) }
        kinetic = m / 2 * dt(u)^2;
        potential = k / 2 * u^2;
    }
}

fn main() {}
