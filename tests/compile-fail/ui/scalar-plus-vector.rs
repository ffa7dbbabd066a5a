use model::lagrangian;

lagrangian! {
    pub Mixed {
        coordinates { u }
        parameters { m }
        let r = [u, 0, 0];
        kinetic = m / 2 * dot(dt(r), dt(r)) + r;
    }
}

fn main() {}
