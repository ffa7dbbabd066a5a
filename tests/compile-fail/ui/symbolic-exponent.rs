use model::lagrangian;

lagrangian! {
    pub Power {
        coordinates { u }
        parameters { m, k, n }
        kinetic = m / 2 * dt(u)^2;
        potential = k * u^n;
    }
}

fn main() {}
