//! The part grammars, one per category of the things clipart shows.
//!
//! Each grammar builds one [`Object`] from a [`Builder`]: random proportions, optional
//! parts and part counts, colours from material slots. The conventions every grammar
//! keeps are in [`crate::object`] (about 100 units, standing on `y = 0`, front +Z,
//! symmetric about `x = 0` where the thing is). Categories are grouped (`seats`,
//! `road_vehicles`…) so that a whole group can be held out of training and the model
//! judged on things it never saw.

use clipflip_geom::Rng;

use crate::object::{Builder, Object};
use crate::palette::Theme;

mod aircraft;
mod appliances;
mod bathroom;
mod boats;
mod buildings;
mod containers;
mod cycles;
mod electronics;
mod furniture;
mod lamps;
mod seats;
mod tools;
mod trains;
mod vehicles;

/// One category: its name, its group, its palette theme and its grammar.
#[derive(Clone, Copy)]
pub struct Category {
    pub name: &'static str,
    pub group: &'static str,
    pub theme: Theme,
    make: fn(&mut Builder),
}

impl std::fmt::Debug for Category {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.group, self.name)
    }
}

impl Category {
    pub const fn new(
        name: &'static str,
        group: &'static str,
        theme: Theme,
        make: fn(&mut Builder),
    ) -> Category {
        Category {
            name,
            group,
            theme,
            make,
        }
    }

    /// The object of this category grown from `seed`.
    pub fn object(&self, seed: u64) -> Object {
        let mut rng = Rng::new(seed);
        let mut b = Builder::new(&mut rng, self.theme);
        (self.make)(&mut b);
        b.finish(self.name, self.group)
    }
}

/// Every category, grouped.
pub fn categories() -> Vec<Category> {
    let mut all = Vec::new();
    all.extend_from_slice(seats::CATEGORIES);
    all.extend_from_slice(furniture::CATEGORIES);
    all.extend_from_slice(bathroom::CATEGORIES);
    all.extend_from_slice(appliances::CATEGORIES);
    all.extend_from_slice(electronics::CATEGORIES);
    all.extend_from_slice(lamps::CATEGORIES);
    all.extend_from_slice(buildings::CATEGORIES);
    all.extend_from_slice(containers::CATEGORIES);
    all.extend_from_slice(tools::CATEGORIES);
    all.extend_from_slice(vehicles::CATEGORIES);
    all.extend_from_slice(cycles::CATEGORIES);
    all.extend_from_slice(trains::CATEGORIES);
    all.extend_from_slice(aircraft::CATEGORIES);
    all.extend_from_slice(boats::CATEGORIES);
    all
}

/// The category of this name.
pub fn category(name: &str) -> Option<Category> {
    categories().into_iter().find(|c| c.name == name)
}

/// How often clipart draws a thing of `group` from a view (`front` covers front and
/// back, `side` left and right), relative to its most usual view: cars and trains are
/// drawn from the side, appliances and furniture from the front, aircraft from above or
/// the side. Every object is still drawn from every view; training weighs each drawing
/// by this, so the model's prior over what a drawing shows is the prior of real clipart
/// rather than of a uniform camera. Three-quarter views weigh 1.
pub fn view_weight(group: &str, view: clipflip_geom::View) -> f64 {
    use clipflip_geom::View;
    let (front, side, top) = match group {
        "seats" => (1.0, 0.5, 0.2),
        "tables" => (1.0, 0.5, 0.4),
        "beds" => (0.6, 1.0, 0.4),
        "storage" => (1.0, 0.3, 0.2),
        "appliances" => (1.0, 0.3, 0.3),
        "electronics" => (1.0, 0.4, 0.2),
        "lamps" => (1.0, 0.5, 0.1),
        "buildings" => (1.0, 0.5, 0.3),
        "containers" => (1.0, 0.5, 0.3),
        "tools" => (1.0, 0.3, 0.2),
        "bathroom" => (1.0, 0.6, 0.4),
        "road_vehicles" | "cycles" | "trains" => (0.3, 1.0, 0.25),
        "aircraft" => (0.4, 1.0, 1.0),
        "boats" => (0.3, 1.0, 0.6),
        _ => (1.0, 1.0, 1.0),
    };
    match view {
        View::Front => front,
        // The back of a thing is drawn less often than its front.
        View::Back => 0.5 * front,
        View::Left | View::Right => 0.6 * side,
        View::Top | View::Bottom => top,
    }
}

/// The category groups, in order of first appearance.
pub fn groups() -> Vec<&'static str> {
    let mut g: Vec<&'static str> = Vec::new();
    for c in categories() {
        if !g.contains(&c.group) {
            g.push(c.group);
        }
    }
    g
}
