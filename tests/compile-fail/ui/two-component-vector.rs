use model::lagrangian;

lagrangian! {
    pub Planar {
        coordinates { u }
        parameters { m, k }
        kinetic = m / 2 * dt(u)^2;
        potential = k / 2 * norm([u, 0])^2;
    }
}

fn main() {}
