use model::lagrangian;

lagrangian! {
    pub Several {
        coordinates { u, u }
        parameters { m, t }
        kinetic = m / 2 * dt(u)^2;
        potential = k * u^2;
    }
}

fn main() {}
