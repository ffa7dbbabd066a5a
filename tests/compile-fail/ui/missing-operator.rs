use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { m, k }
        kinetic = m / 2 * dt(u)^2;
        potential = k u^2;
    }
}

fn main() {}
