use model::lagrangian;

lagrangian! {
    pub Root {
        coordinates { u }
        parameters { m, k }
        kinetic = m / 2 * dt(u)^2;
        potential = k * u^0.5;
    }
}

fn main() {}
