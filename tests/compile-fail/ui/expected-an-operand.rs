use model::lagrangian;

lagrangian! {
    pub Spring {
        coordinates { u }
        parameters { m }
        kinetic = m * / 2 * dt(u)^2;
    }
}

fn main() {}
