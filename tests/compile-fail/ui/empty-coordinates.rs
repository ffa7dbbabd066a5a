use model::lagrangian;

lagrangian! {
    pub Nothing {
        coordinates { }
        parameters { m }
        kinetic = m;
    }
}

fn main() {}
