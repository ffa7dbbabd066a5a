use model::lagrangian;

lagrangian! {
    pub Pushed {
        coordinates { u, v }
        parameters { m, f }
        kinetic = m / 2 * (dt(u)^2 + dt(v)^2);
        forces { u: f }
        forces { v: f }
    }
}

fn main() {}
