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
