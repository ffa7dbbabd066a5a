use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { m }
        kinetic = m / 2f64 * dt(u)^2;
    }
}

fn main() {}
