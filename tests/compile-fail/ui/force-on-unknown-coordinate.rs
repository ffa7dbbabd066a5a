use model::lagrangian;

lagrangian! {
    pub Pushed {
        coordinates { u }
        parameters { m, f }
        kinetic = m / 2 * dt(u)^2;
        forces { w: f }
    }
}

fn main() {}
