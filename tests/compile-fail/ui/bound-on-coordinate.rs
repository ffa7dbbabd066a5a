use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u > 0 }
        parameters { m }
        kinetic = m / 2 * dt(u)^2;
    }
}

fn main() {}
