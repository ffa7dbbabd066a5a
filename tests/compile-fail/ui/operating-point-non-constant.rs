use model::lagrangian;

lagrangian! {
    pub Tilted {
        coordinates { theta [rad], phi [rad] }
        parameters { m > 0, l > 0 }
        kinetic = m / 2 * l^2 * (dt(theta)^2 + dt(phi)^2);
        operating_point { theta = l / 2, phi = theta }
    }
}

fn main() {}
