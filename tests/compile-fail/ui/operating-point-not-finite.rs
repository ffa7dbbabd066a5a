use model::lagrangian;

lagrangian! {
    pub Tilted {
        coordinates { theta [rad] }
        parameters { m > 0, l > 0 }
        kinetic = m / 2 * l^2 * dt(theta)^2;
        operating_point { theta = exp(1000) }
    }
}

fn main() {}
