use model::lagrangian;

lagrangian! {
    pub Typo {
        coordinates { u }
        parameters { m, k }
        kinetic = m / 2 * dt(u)^2;
        potential = k / 2 * u^2;
        generate { sensitivity }
    }
}

fn main() {}
