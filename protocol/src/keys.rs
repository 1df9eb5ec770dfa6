//! Every Zenoh key expression of the protocol is built here; call sites never
//! format a key.
//!
//! Keys have two shapes under the root [`ROOT`] (`detrive/v1`, the major
//! protocol version):
//!
//! * world-level: `detrive/v1/<world>/<topic>` (four chunks);
//! * vehicle-level: `detrive/v1/<world>/<vehicle>/<topic>[/<name>]` (five or six chunks).
//!
//! Because the two shapes differ in length, no vehicle id can collide with a
//! world-level topic. [`Key`] is a typed, parseable key; [`Pattern`] builds
//! the wildcard expressions that subscribers and liveliness queries use.

use crate::ids::{AgentId, IdError, SensorId, VehicleId, WorldId};
use crate::messages::MessageKind;

/// The root of every key; the `v1` is the protocol's major version.
pub const ROOT: &str = "detrive/v1";

/// The kinds of privileged data, each on `privileged/<name>`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Privileged {
    /// Ground-truth objects ([`crate::GroundTruthObjects`]).
    Objects,
    /// Bird's-eye view raster ([`crate::BirdsEyeView`]).
    Bev,
    /// Expert label ([`crate::ExpertLabel`]).
    Expert,
    /// True ego state ([`crate::EgoState`]).
    Ego,
}

impl Privileged {
    /// Every kind.
    pub const ALL: [Self; 4] = [Self::Objects, Self::Bev, Self::Expert, Self::Ego];

    /// The last chunk of its key.
    pub fn chunk(self) -> &'static str {
        match self {
            Self::Objects => "objects",
            Self::Bev => "bev",
            Self::Expert => "expert",
            Self::Ego => "ego",
        }
    }

    fn from_chunk(chunk: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.chunk() == chunk)
    }

    fn message(self) -> MessageKind {
        match self {
            Self::Objects => MessageKind::GroundTruthObjects,
            Self::Bev => MessageKind::BirdsEyeView,
            Self::Expert => MessageKind::ExpertLabel,
            Self::Ego => MessageKind::EgoState,
        }
    }
}

/// One concrete key of the protocol.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Key {
    /// `<world>/info`: the [`crate::WorldInfo`] of a world.
    WorldInfo {
        /// The world.
        world: WorldId,
    },
    /// `<world>/presence`: liveliness token of the simulator running the world.
    WorldPresence {
        /// The world.
        world: WorldId,
    },
    /// `<world>/<vehicle>/presence`: liveliness token of a vehicle, held by its simulator.
    VehiclePresence {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
    },
    /// `<world>/<vehicle>/claim/<agent>`: liveliness token of the agent controlling a vehicle.
    Claim {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
        /// The agent holding the claim.
        agent: AgentId,
    },
    /// `<world>/<vehicle>/holder/<agent>`: liveliness token of the simulator
    /// while it applies that agent's actions to the vehicle: its answer to
    /// the claims it has seen, which an agent waits for before it drives.
    Holder {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
        /// The agent whose claim the simulator follows.
        agent: AgentId,
    },
    /// `<world>/<vehicle>/camera/<sensor>`: [`crate::CameraFrame`]s.
    Camera {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
        /// The camera.
        sensor: SensorId,
    },
    /// `<world>/<vehicle>/speed`: [`crate::Speed`].
    Speed {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
    },
    /// `<world>/<vehicle>/route`: [`crate::Route`].
    Route {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
    },
    /// `<world>/<vehicle>/action`: [`crate::Action`]s from the agent.
    Action {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
    },
    /// `<world>/<vehicle>/episode`: [`crate::Episode`] start and end.
    Episode {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
    },
    /// `<world>/<vehicle>/events`: [`crate::Event`]s.
    Events {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
    },
    /// `<world>/<vehicle>/privileged/<kind>`: ground truth, denied to agents under evaluation.
    Privileged {
        /// The world.
        world: WorldId,
        /// The vehicle.
        vehicle: VehicleId,
        /// Which ground truth.
        kind: Privileged,
    },
}

/// Why a string is not a key of this protocol.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum KeyError {
    /// It does not start with [`ROOT`].
    #[error("key {key:?} is not under {ROOT}/ (another protocol version or application?)")]
    NotUnderRoot {
        /// The key.
        key: String,
    },
    /// It has a shape no key of the protocol has.
    #[error("key {key:?} is not a Detrive key: {reason}")]
    UnknownShape {
        /// The key.
        key: String,
        /// What does not fit.
        reason: &'static str,
    },
    /// One of its chunks is not a valid id.
    #[error("key {key:?}: {source}")]
    BadId {
        /// The key.
        key: String,
        /// Why the chunk is not an id.
        source: IdError,
    },
}

impl Key {
    /// The key expression, for example `detrive/v1/town01/ego0/camera/front`.
    pub fn expr(&self) -> String {
        match self {
            Self::WorldInfo { world } => format!("{ROOT}/{world}/info"),
            Self::WorldPresence { world } => format!("{ROOT}/{world}/presence"),
            Self::VehiclePresence { world, vehicle } => {
                format!("{ROOT}/{world}/{vehicle}/presence")
            }
            Self::Claim {
                world,
                vehicle,
                agent,
            } => format!("{ROOT}/{world}/{vehicle}/claim/{agent}"),
            Self::Holder {
                world,
                vehicle,
                agent,
            } => format!("{ROOT}/{world}/{vehicle}/holder/{agent}"),
            Self::Camera {
                world,
                vehicle,
                sensor,
            } => format!("{ROOT}/{world}/{vehicle}/camera/{sensor}"),
            Self::Speed { world, vehicle } => format!("{ROOT}/{world}/{vehicle}/speed"),
            Self::Route { world, vehicle } => format!("{ROOT}/{world}/{vehicle}/route"),
            Self::Action { world, vehicle } => format!("{ROOT}/{world}/{vehicle}/action"),
            Self::Episode { world, vehicle } => format!("{ROOT}/{world}/{vehicle}/episode"),
            Self::Events { world, vehicle } => format!("{ROOT}/{world}/{vehicle}/events"),
            Self::Privileged {
                world,
                vehicle,
                kind,
            } => format!("{ROOT}/{world}/{vehicle}/privileged/{}", kind.chunk()),
        }
    }

    /// The name of the key's family (`world_info`, `camera`,
    /// `privileged_bev`, ...), as the Python mirror's `ParsedKey.name`.
    pub fn family(&self) -> &'static str {
        match self {
            Self::WorldInfo { .. } => "world_info",
            Self::WorldPresence { .. } => "world_presence",
            Self::VehiclePresence { .. } => "vehicle_presence",
            Self::Claim { .. } => "claim",
            Self::Holder { .. } => "holder",
            Self::Camera { .. } => "camera",
            Self::Speed { .. } => "speed",
            Self::Route { .. } => "route",
            Self::Action { .. } => "action",
            Self::Episode { .. } => "episode",
            Self::Events { .. } => "events",
            Self::Privileged { kind, .. } => match kind {
                Privileged::Objects => "privileged_objects",
                Privileged::Bev => "privileged_bev",
                Privileged::Expert => "privileged_expert",
                Privileged::Ego => "privileged_ego",
            },
        }
    }

    /// The message type published on this key; `None` for liveliness keys.
    pub fn message(&self) -> Option<MessageKind> {
        match self {
            Self::WorldInfo { .. } => Some(MessageKind::WorldInfo),
            Self::WorldPresence { .. }
            | Self::VehiclePresence { .. }
            | Self::Claim { .. }
            | Self::Holder { .. } => None,
            Self::Camera { .. } => Some(MessageKind::CameraFrame),
            Self::Speed { .. } => Some(MessageKind::Speed),
            Self::Route { .. } => Some(MessageKind::Route),
            Self::Action { .. } => Some(MessageKind::Action),
            Self::Episode { .. } => Some(MessageKind::Episode),
            Self::Events { .. } => Some(MessageKind::Event),
            Self::Privileged { kind, .. } => Some(kind.message()),
        }
    }

    /// The world this key belongs to.
    pub fn world(&self) -> &WorldId {
        match self {
            Self::WorldInfo { world }
            | Self::WorldPresence { world }
            | Self::VehiclePresence { world, .. }
            | Self::Claim { world, .. }
            | Self::Holder { world, .. }
            | Self::Camera { world, .. }
            | Self::Speed { world, .. }
            | Self::Route { world, .. }
            | Self::Action { world, .. }
            | Self::Episode { world, .. }
            | Self::Events { world, .. }
            | Self::Privileged { world, .. } => world,
        }
    }

    /// The vehicle this key belongs to; `None` for world-level keys.
    pub fn vehicle(&self) -> Option<&VehicleId> {
        match self {
            Self::WorldInfo { .. } | Self::WorldPresence { .. } => None,
            Self::VehiclePresence { vehicle, .. }
            | Self::Claim { vehicle, .. }
            | Self::Holder { vehicle, .. }
            | Self::Camera { vehicle, .. }
            | Self::Speed { vehicle, .. }
            | Self::Route { vehicle, .. }
            | Self::Action { vehicle, .. }
            | Self::Episode { vehicle, .. }
            | Self::Events { vehicle, .. }
            | Self::Privileged { vehicle, .. } => Some(vehicle),
        }
    }

    /// One key of every family, for tables, tools and tests (in the order of
    /// the key table in PROTOCOL.md).
    pub fn every_family(
        world: &WorldId,
        vehicle: &VehicleId,
        sensor: &SensorId,
        agent: &AgentId,
    ) -> Vec<Self> {
        let (w, v) = (world.clone(), vehicle.clone());
        let mut keys = vec![
            Self::WorldInfo { world: w.clone() },
            Self::WorldPresence { world: w.clone() },
            Self::VehiclePresence {
                world: w.clone(),
                vehicle: v.clone(),
            },
            Self::Claim {
                world: w.clone(),
                vehicle: v.clone(),
                agent: agent.clone(),
            },
            Self::Holder {
                world: w.clone(),
                vehicle: v.clone(),
                agent: agent.clone(),
            },
            Self::Camera {
                world: w.clone(),
                vehicle: v.clone(),
                sensor: sensor.clone(),
            },
            Self::Speed {
                world: w.clone(),
                vehicle: v.clone(),
            },
            Self::Route {
                world: w.clone(),
                vehicle: v.clone(),
            },
            Self::Action {
                world: w.clone(),
                vehicle: v.clone(),
            },
            Self::Episode {
                world: w.clone(),
                vehicle: v.clone(),
            },
            Self::Events {
                world: w.clone(),
                vehicle: v.clone(),
            },
        ];
        keys.extend(Privileged::ALL.map(|kind| Self::Privileged {
            world: w.clone(),
            vehicle: v.clone(),
            kind,
        }));
        keys
    }

    /// Parses a concrete key (as found on a received sample).
    pub fn parse(key: &str) -> Result<Self, KeyError> {
        let rest = key
            .strip_prefix(ROOT)
            .and_then(|r| r.strip_prefix('/'))
            .ok_or_else(|| KeyError::NotUnderRoot {
                key: key.to_owned(),
            })?;
        let chunks: Vec<&str> = rest.split('/').collect();
        let shape = |reason| KeyError::UnknownShape {
            key: key.to_owned(),
            reason,
        };
        let id_err = |source| KeyError::BadId {
            key: key.to_owned(),
            source,
        };
        let world = WorldId::new(chunks[0]).map_err(id_err)?;
        match chunks[1..] {
            ["info"] => Ok(Self::WorldInfo { world }),
            ["presence"] => Ok(Self::WorldPresence { world }),
            [_] => Err(shape("unknown world-level topic")),
            [vehicle, ref topic @ ..] => {
                let vehicle = VehicleId::new(vehicle).map_err(id_err)?;
                match *topic {
                    ["presence"] => Ok(Self::VehiclePresence { world, vehicle }),
                    ["speed"] => Ok(Self::Speed { world, vehicle }),
                    ["route"] => Ok(Self::Route { world, vehicle }),
                    ["action"] => Ok(Self::Action { world, vehicle }),
                    ["episode"] => Ok(Self::Episode { world, vehicle }),
                    ["events"] => Ok(Self::Events { world, vehicle }),
                    ["camera", sensor] => Ok(Self::Camera {
                        world,
                        vehicle,
                        sensor: SensorId::new(sensor).map_err(id_err)?,
                    }),
                    ["claim", agent] => Ok(Self::Claim {
                        world,
                        vehicle,
                        agent: AgentId::new(agent).map_err(id_err)?,
                    }),
                    ["holder", agent] => Ok(Self::Holder {
                        world,
                        vehicle,
                        agent: AgentId::new(agent).map_err(id_err)?,
                    }),
                    ["privileged", kind] => Ok(Self::Privileged {
                        world,
                        vehicle,
                        kind: Privileged::from_chunk(kind)
                            .ok_or_else(|| shape("unknown privileged topic"))?,
                    }),
                    _ => Err(shape("unknown vehicle-level topic")),
                }
            }
            [] => Err(shape("no topic after the world")),
        }
    }
}

impl std::fmt::Display for Key {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.expr())
    }
}

/// Wildcard key expressions for subscribers and liveliness queries.
///
/// A pattern fixes a world and a vehicle or leaves them open (`*`):
/// `Pattern::world(&w).any_vehicle().cameras()` is
/// `detrive/v1/<w>/*/camera/*`.
#[derive(Debug, Clone, Default)]
pub struct Pattern {
    world: Option<WorldId>,
    vehicle: Option<VehicleId>,
}

impl Pattern {
    /// Every world, every vehicle.
    pub fn any_world() -> Self {
        Self::default()
    }

    /// One world, every vehicle.
    pub fn world(world: &WorldId) -> Self {
        Self {
            world: Some(world.clone()),
            vehicle: None,
        }
    }

    /// Keep the world, match every vehicle.
    pub fn any_vehicle(self) -> Self {
        Self {
            vehicle: None,
            ..self
        }
    }

    /// Keep the world, match one vehicle.
    pub fn vehicle(self, vehicle: &VehicleId) -> Self {
        Self {
            vehicle: Some(vehicle.clone()),
            ..self
        }
    }

    fn world_chunk(&self) -> &str {
        self.world.as_ref().map_or("*", WorldId::as_str)
    }

    fn vehicle_prefix(&self) -> String {
        let vehicle = self.vehicle.as_ref().map_or("*", VehicleId::as_str);
        format!("{ROOT}/{}/{vehicle}", self.world_chunk())
    }

    /// World info of the matched worlds.
    pub fn world_info(&self) -> String {
        format!("{ROOT}/{}/info", self.world_chunk())
    }

    /// Simulator liveliness of the matched worlds.
    pub fn world_presence(&self) -> String {
        format!("{ROOT}/{}/presence", self.world_chunk())
    }

    /// Vehicle liveliness of the matched vehicles.
    pub fn vehicle_presence(&self) -> String {
        format!("{}/presence", self.vehicle_prefix())
    }

    /// Claims of the matched vehicles, by any agent.
    pub fn claims(&self) -> String {
        format!("{}/claim/*", self.vehicle_prefix())
    }

    /// The simulator's holder tokens of the matched vehicles.
    pub fn holders(&self) -> String {
        format!("{}/holder/*", self.vehicle_prefix())
    }

    /// Every camera of the matched vehicles.
    pub fn cameras(&self) -> String {
        format!("{}/camera/*", self.vehicle_prefix())
    }

    /// Speed of the matched vehicles.
    pub fn speed(&self) -> String {
        format!("{}/speed", self.vehicle_prefix())
    }

    /// Route of the matched vehicles.
    pub fn route(&self) -> String {
        format!("{}/route", self.vehicle_prefix())
    }

    /// Actions for the matched vehicles.
    pub fn actions(&self) -> String {
        format!("{}/action", self.vehicle_prefix())
    }

    /// Episode control of the matched vehicles.
    pub fn episodes(&self) -> String {
        format!("{}/episode", self.vehicle_prefix())
    }

    /// Events of the matched vehicles.
    pub fn events(&self) -> String {
        format!("{}/events", self.vehicle_prefix())
    }

    /// All privileged data of the matched vehicles.
    pub fn privileged(&self) -> String {
        format!("{}/privileged/*", self.vehicle_prefix())
    }

    /// One kind of privileged data of the matched vehicles.
    pub fn privileged_kind(&self, kind: Privileged) -> String {
        format!("{}/privileged/{}", self.vehicle_prefix(), kind.chunk())
    }

    /// Every key of the matched worlds, world-level and vehicle-level.
    pub fn every_key(&self) -> String {
        format!("{ROOT}/{}/**", self.world_chunk())
    }

    /// Everything about the matched vehicles. Note that `**` matches zero
    /// chunks too, so this also matches the world-level key whose topic
    /// equals the vehicle chunk (`<world>/info` for `*` or a vehicle named
    /// `info`); parse received keys with [`Key::parse`] to tell them apart.
    pub fn all_vehicle_keys(&self) -> String {
        format!("{}/**", self.vehicle_prefix())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ids() -> (WorldId, VehicleId) {
        (
            WorldId::new("town01").unwrap(),
            VehicleId::new("ego0").unwrap(),
        )
    }

    #[test]
    fn every_key_parses_back() {
        let (world, vehicle) = ids();
        let sensor = SensorId::new("front").unwrap();
        let agent = AgentId::new("agent-7").unwrap();
        let keys = Key::every_family(&world, &vehicle, &sensor, &agent);
        assert_eq!(keys.len(), 15);
        for key in keys {
            assert_eq!(Key::parse(&key.expr()), Ok(key.clone()), "{key}");
        }
    }

    #[test]
    fn a_vehicle_named_like_a_topic_does_not_collide() {
        let world = WorldId::new("w").unwrap();
        let vehicle = VehicleId::new("info").unwrap();
        let speed = Key::Speed {
            world: world.clone(),
            vehicle,
        };
        assert_eq!(speed.expr(), "detrive/v1/w/info/speed");
        assert!(matches!(Key::parse(&speed.expr()), Ok(Key::Speed { .. })));
        assert_eq!(
            Key::parse("detrive/v1/w/info"),
            Ok(Key::WorldInfo { world })
        );
    }

    #[test]
    fn rejects_foreign_and_malformed_keys() {
        assert!(matches!(
            Key::parse("detrive/v2/w/info"),
            Err(KeyError::NotUnderRoot { .. })
        ));
        assert!(matches!(
            Key::parse("detrive/v1/w/nope"),
            Err(KeyError::UnknownShape { .. })
        ));
        assert!(matches!(
            Key::parse("detrive/v1/w/v/privileged/secrets"),
            Err(KeyError::UnknownShape { .. })
        ));
        assert!(matches!(
            Key::parse("detrive/v1/w/*/speed"),
            Err(KeyError::BadId { .. })
        ));
        assert!(matches!(
            Key::parse("detrive/v1//v/speed"),
            Err(KeyError::BadId { .. })
        ));
    }

    #[test]
    fn patterns_fix_or_open_world_and_vehicle() {
        let (world, vehicle) = ids();
        assert_eq!(Pattern::any_world().cameras(), "detrive/v1/*/*/camera/*");
        assert_eq!(Pattern::world(&world).speed(), "detrive/v1/town01/*/speed");
        assert_eq!(
            Pattern::world(&world).vehicle(&vehicle).claims(),
            "detrive/v1/town01/ego0/claim/*"
        );
        assert_eq!(
            Pattern::world(&world).world_info(),
            "detrive/v1/town01/info"
        );
        assert_eq!(
            Pattern::any_world().world_presence(),
            "detrive/v1/*/presence"
        );
        assert_eq!(
            Pattern::world(&world).vehicle(&vehicle).all_vehicle_keys(),
            "detrive/v1/town01/ego0/**"
        );
        assert_eq!(Pattern::world(&world).every_key(), "detrive/v1/town01/**");
        assert_eq!(Pattern::any_world().every_key(), "detrive/v1/*/**");
    }
}
