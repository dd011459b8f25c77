//! SharedGroups and the Links that instance them. A file lists its SharedGroups by name in
//! `shared_groups`; each is built once, when the first Link names it, and every Link to it
//! shares it, as in Java 3D. A Link that would make a SharedGroup reach itself is refused at
//! that Link, with the chain of names that closes the cycle.

use super::{Builder, Built, invalid};
use crate::format::{Located, SharedGroupDesc};
use j3d_core::{Link, SharedGroup};
use std::cell::RefCell;
use std::collections::HashMap;

/// The file's SharedGroups: their descriptions and those built so far.
pub(super) struct SharedGroups<'a> {
    descs: &'a [Located<SharedGroupDesc>],
    built: RefCell<HashMap<&'a str, SharedGroup>>,
    /// The SharedGroups being built, outermost first: a Link to one of them is a cycle.
    building: RefCell<Vec<&'a str>>,
}

impl<'a> SharedGroups<'a> {
    pub(super) fn new(descs: &'a [Located<SharedGroupDesc>]) -> Self {
        SharedGroups {
            descs,
            built: RefCell::default(),
            building: RefCell::default(),
        }
    }
}

impl<'a> Builder<'a> {
    /// A `Link` to the SharedGroup named `name`, built now if no Link has named it before.
    pub(super) fn link(&self, name: &str) -> Built<Link> {
        Ok(Link::new(&self.shared_group(name)?))
    }

    /// The SharedGroup named `name`: refused when there is none, or when it is being built
    /// (it would reach itself).
    fn shared_group(&self, name: &str) -> Built<SharedGroup> {
        let shared = &self.shared;
        if let Some(group) = shared.built.borrow().get(name) {
            return Ok(group.clone());
        }
        if shared.building.borrow().contains(&name) {
            let chain = shared.building.borrow().join(" → ");
            return Err(invalid(
                "shared_group",
                format!(
                    "this Link makes a cycle: SharedGroup {chain} → {name} (a SharedGroup may not reach itself through Links)"
                ),
            ));
        }
        let Some(desc) = shared.descs.iter().find(|d| d.value.name == name) else {
            let names: Vec<&str> = shared.descs.iter().map(|d| d.value.name.as_str()).collect();
            return Err(invalid(
                "shared_group",
                if names.is_empty() {
                    format!("no SharedGroup is named \"{name}\": the file has no shared_groups")
                } else {
                    format!(
                        "no SharedGroup is named \"{name}\" (the file's shared_groups: {})",
                        names.join(", ")
                    )
                },
            ));
        };
        self.build_shared_group(desc)
    }

    fn build_shared_group(&self, desc: &'a Located<SharedGroupDesc>) -> Built<SharedGroup> {
        let name = desc.value.name.as_str();
        let shared = &self.shared;
        shared.building.borrow_mut().push(name);
        let group = desc.build(|d| {
            let group = SharedGroup::new();
            group.set_name(d.name.clone());
            self.add_children(&group, &d.children)?;
            Ok(group)
        });
        shared.building.borrow_mut().pop();
        let group = group?;
        shared.built.borrow_mut().insert(name, group.clone());
        Ok(group)
    }

    /// Refuses a SharedGroup without a name, or with the name of one listed before it.
    pub(super) fn check_shared_group_names(&self) -> Built<()> {
        let descs = self.shared.descs;
        for (i, d) in descs.iter().enumerate() {
            d.build(|d| {
                if d.name.is_empty() {
                    return Err(invalid("name", "a SharedGroup's name may not be empty"));
                }
                match descs[..i].iter().find(|e| e.value.name == d.name) {
                    Some(first) => Err(invalid(
                        "name",
                        format!(
                            "a SharedGroup named \"{}\" is already listed, at line {}",
                            d.name, first.at.line
                        ),
                    )),
                    None => Ok(()),
                }
            })?;
        }
        Ok(())
    }

    /// Builds the SharedGroups no Link has named: their mistakes are mistakes of the file
    /// too.
    pub(super) fn build_unlinked_shared_groups(&self) -> Built<()> {
        for d in self.shared.descs {
            if !self
                .shared
                .built
                .borrow()
                .contains_key(d.value.name.as_str())
            {
                self.build_shared_group(d)?;
            }
        }
        Ok(())
    }
}
