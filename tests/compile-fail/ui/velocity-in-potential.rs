use model::lagrangian;

lagrangian! {
    pub Drag {
        coordinates { u }
        parameters { m, c }
        kinetic = m / 2 * dt(u)^2;
        potential = c * dt(u) * u;
    }
}

fn main() {}
