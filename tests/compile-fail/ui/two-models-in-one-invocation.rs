use model::lagrangian;

lagrangian! {
    pub First {
        coordinates { u }
        parameters { m }
        kinetic = m / 2 * dt(u)^2;
    }
    pub Second {
        coordinates { v }
        parameters { m }
        kinetic = m / 2 * dt(v)^2;
    }
}

fn main() {}
