use model::lagrangian;

lagrangian! {
    pub Nothing {
        parameters { m }
        kinetic = m;
    }
}

fn main() {}
