use model::lagrangian;

lagrangian! {
    pub Point {
        coordinates { u }
        parameters { m }
        kinetic = m / 2 * [dt(u), 0, 0];
    }
}

fn main() {}
