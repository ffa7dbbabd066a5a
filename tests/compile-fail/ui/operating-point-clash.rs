use model::lagrangian;

lagrangian! {
    pub Clash {
        coordinates { theta }
        parameters { m, theta_0 }
        kinetic = m / 2 * dt(theta)^2;
        potential = m * (theta - theta_0)^2;
    }
}

fn main() {}
