use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { m }
        kinetic = m / 99999999999999999999 * dt(u)^2;
    }
}

fn main() {}
