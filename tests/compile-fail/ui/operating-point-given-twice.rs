use model::lagrangian;

lagrangian! {
    pub Tilted {
        coordinates { theta [rad] }
        parameters { m > 0, l > 0 }
        kinetic = m / 2 * l^2 * dt(theta)^2;
        operating_point { theta = 0.1, theta = 0.2 }
    }
}

fn main() {}
