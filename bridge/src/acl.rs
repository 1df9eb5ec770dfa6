//! Zenoh access control from a roster: who may drive which vehicles.
//!
//! A roster names the simulators, the evaluators and the agents of a lab
//! and, for each agent, the vehicles it may drive. [`Roster::access_control`]
//! turns it into the `access_control` block of the router's Zenoh config
//! (Zenoh's own ACL; nothing here filters messages itself):
//!
//! * a **simulator** may do anything under its worlds' keys;
//! * an **agent** may claim its vehicles and publish their actions, and
//!   receives their camera frames, speed, route and episode control, the
//!   world's info and the liveliness tokens it waits on; nothing of other
//!   vehicles, no events, and no privileged keys unless the roster says
//!   `privileged: true` (a training agent, not one under evaluation);
//! * an **evaluator** receives everything (events, privileged data) and
//!   publishes nothing;
//! * anyone else, and anything not listed, is denied (`default_permission:
//!   "deny"`).
//!
//! Identities are matched by the common name of their TLS certificate
//! (`detrive certs` makes certificates whose common name is the identity)
//! or by their user name with user/password authentication.
//!
//! Zenoh matches a message against a rule when the rule's key expression
//! *includes* the message's, so the agents' world-wide subscriptions
//! (`<world>/*/camera/*`) are allowed as declarations, and what reaches the
//! agent is filtered sample by sample on the router's egress, by the
//! concrete key.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use detrive_protocol::keys::Pattern;
use detrive_protocol::{VehicleId, WorldId};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

/// Why a roster could not become an access-control config.
#[derive(Debug, thiserror::Error)]
pub enum AclError {
    /// Reading or writing a file.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A file that is not the JSON5 it should be.
    #[error("{path}: {reason}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        reason: String,
    },
    /// A roster that parses but does not make sense.
    #[error("roster: {0}")]
    Invalid(String),
}

/// How the router recognises an identity.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Auth {
    /// The common name of the TLS client certificate (mutual TLS).
    #[default]
    Tls,
    /// The user name of user/password authentication.
    Usrpwd,
}

/// An agent and the vehicles it may drive.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AgentEntry {
    /// The identity (certificate common name or user name).
    pub identity: String,
    /// The vehicles it may claim, drive and observe.
    pub vehicles: Vec<VehicleId>,
    /// Whether it may also read the vehicles' privileged keys (ground
    /// truth, expert labels): for training agents, never for one under
    /// evaluation.
    #[serde(default)]
    pub privileged: bool,
}

/// Who may do what, for one world or all of them.
///
/// ```json5
/// {
///   world: "lab",               // absent: every world
///   auth: "tls",                // or "usrpwd"
///   simulators: ["simulator"],
///   evaluators: ["evaluator"],
///   agents: [
///     { identity: "agent-a", vehicles: ["ego0", "ego1"] },
///     { identity: "trainer", vehicles: ["ego2"], privileged: true },
///   ],
/// }
/// ```
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Roster {
    /// The world the roster governs; every world when absent.
    #[serde(default)]
    pub world: Option<WorldId>,
    /// How identities are recognised.
    #[serde(default)]
    pub auth: Auth,
    /// Identities that run simulators.
    pub simulators: Vec<String>,
    /// Identities that evaluate: they read everything and publish nothing.
    #[serde(default)]
    pub evaluators: Vec<String>,
    /// The agents and their vehicles.
    #[serde(default)]
    pub agents: Vec<AgentEntry>,
}

/// What [`write_router_config`] wrote, for the command's report.
#[derive(Debug, Clone, Serialize)]
pub struct AclReport {
    /// The router config written.
    pub router_config: PathBuf,
    /// Each identity with its role and vehicles.
    pub identities: Vec<IdentityReport>,
}

/// One identity of the roster, as the report shows it.
#[derive(Debug, Clone, Serialize)]
pub struct IdentityReport {
    /// The identity.
    pub identity: String,
    /// `simulator`, `evaluator` or `agent`.
    pub role: &'static str,
    /// The vehicles of an agent.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub vehicles: Vec<VehicleId>,
    /// Whether an agent reads privileged keys.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub privileged: bool,
}

/// One ACL rule: allow `messages` on `keys` in `flows`.
struct Rule<'a> {
    id: String,
    flows: &'a [&'a str],
    messages: &'a [&'a str],
    keys: Vec<String>,
}

impl Rule<'_> {
    fn to_json(&self) -> Value {
        json!({
            "id": self.id,
            "permission": "allow",
            "flows": self.flows,
            "messages": self.messages,
            "key_exprs": self.keys,
        })
    }
}

const EVERY_MESSAGE: &[&str] = &[
    "put",
    "delete",
    "declare_subscriber",
    "query",
    "declare_queryable",
    "reply",
    "liveliness_token",
    "declare_liveliness_subscriber",
    "liveliness_query",
];
/// What a reader sends the router: its subscriptions and queries.
const READ_REQUESTS: &[&str] = &[
    "declare_subscriber",
    "declare_liveliness_subscriber",
    "liveliness_query",
    "query",
];
const INGRESS: &[&str] = &["ingress"];
const EGRESS: &[&str] = &["egress"];
const BOTH: &[&str] = &["ingress", "egress"];

impl Roster {
    /// Reads a JSON5 roster and checks it.
    pub fn from_file(path: &Path) -> Result<Self, AclError> {
        let text = std::fs::read_to_string(path).map_err(|source| AclError::Io {
            path: path.to_owned(),
            source,
        })?;
        let roster: Self = json5::from_str(&text).map_err(|e| AclError::Parse {
            path: path.to_owned(),
            reason: e.to_string(),
        })?;
        roster.check()?;
        Ok(roster)
    }

    /// Refuses a roster Zenoh would reject or that says something twice:
    /// an empty or repeated identity, one identity in two roles, an agent
    /// without vehicles, no simulator.
    pub fn check(&self) -> Result<(), AclError> {
        if self.simulators.is_empty() {
            return Err(AclError::Invalid(
                "no simulators: name at least one identity that may run the world".into(),
            ));
        }
        let mut seen = BTreeSet::new();
        let names = self
            .simulators
            .iter()
            .chain(&self.evaluators)
            .chain(self.agents.iter().map(|a| &a.identity));
        for name in names {
            if name.trim().is_empty() {
                return Err(AclError::Invalid("an empty identity".into()));
            }
            if !seen.insert(name.as_str()) {
                return Err(AclError::Invalid(format!(
                    "identity {name:?} appears twice: give each identity one role and one entry"
                )));
            }
        }
        if let Some(agent) = self.agents.iter().find(|a| a.vehicles.is_empty()) {
            return Err(AclError::Invalid(format!(
                "agent {:?} has no vehicles",
                agent.identity
            )));
        }
        Ok(())
    }

    fn world(&self) -> Pattern {
        self.world
            .as_ref()
            .map_or_else(Pattern::any_world, Pattern::world)
    }

    fn subject(&self, identity: &str) -> Value {
        match self.auth {
            Auth::Tls => json!({ "id": identity, "cert_common_names": [identity] }),
            Auth::Usrpwd => json!({ "id": identity, "usernames": [identity] }),
        }
    }

    fn agent_rules(&self, agent: &AgentEntry) -> Vec<Rule<'static>> {
        let world = self.world();
        let name = &agent.identity;
        let per_vehicle = |keys: &dyn Fn(&Pattern) -> Vec<String>| -> Vec<String> {
            agent
                .vehicles
                .iter()
                .flat_map(|v| keys(&world.clone().vehicle(v)))
                .collect()
        };
        let mut observed = vec![world.world_info()];
        observed.extend(per_vehicle(&|v| {
            let mut keys = vec![v.cameras(), v.speed(), v.route(), v.episodes()];
            if agent.privileged {
                keys.push(v.privileged());
            }
            keys
        }));
        let mut tokens = vec![world.world_presence(), world.world_info()];
        tokens.extend(per_vehicle(&|v| vec![v.vehicle_presence(), v.holders()]));
        vec![
            Rule {
                id: format!("{name}: subscribe and query"),
                flows: INGRESS,
                messages: READ_REQUESTS,
                keys: vec![world.every_key()],
            },
            Rule {
                id: format!("{name}: claim its vehicles"),
                flows: INGRESS,
                messages: &["liveliness_token"],
                keys: per_vehicle(&|v| vec![v.claims()]),
            },
            Rule {
                id: format!("{name}: drive its vehicles"),
                flows: INGRESS,
                messages: &["put"],
                keys: per_vehicle(&|v| vec![v.actions()]),
            },
            Rule {
                id: format!("{name}: observe its vehicles"),
                flows: EGRESS,
                messages: &["put"],
                keys: observed,
            },
            // A simulator that exits deletes the world's info (PROTOCOL.md).
            Rule {
                id: format!("{name}: see the world withdrawn"),
                flows: EGRESS,
                messages: &["delete"],
                keys: vec![world.world_info()],
            },
            Rule {
                id: format!("{name}: see the world and its holders"),
                flows: EGRESS,
                messages: &["liveliness_token", "reply"],
                keys: tokens,
            },
            // Who subscribes is not secret, and a publisher needs it to know
            // that its actions have somewhere to go (matching status).
            Rule {
                id: format!("{name}: see subscribers"),
                flows: EGRESS,
                messages: &["declare_subscriber"],
                keys: vec![world.every_key()],
            },
        ]
    }

    /// The `access_control` block of the router's Zenoh config.
    pub fn access_control(&self) -> Value {
        let everything = vec![self.world().every_key()];
        let mut rules = Vec::new();
        let mut subjects = Vec::new();
        let mut policies = Vec::new();
        let mut add = |identity: &str, own: Vec<Rule<'_>>| {
            policies.push(json!({
                "id": identity,
                "rules": own.iter().map(|r| r.id.clone()).collect::<Vec<_>>(),
                "subjects": [identity],
            }));
            subjects.push(self.subject(identity));
            rules.extend(own.iter().map(Rule::to_json));
        };
        for sim in &self.simulators {
            add(
                sim,
                vec![Rule {
                    id: format!("{sim}: run the world"),
                    flows: BOTH,
                    messages: EVERY_MESSAGE,
                    keys: everything.clone(),
                }],
            );
        }
        for evaluator in &self.evaluators {
            add(
                evaluator,
                vec![
                    Rule {
                        id: format!("{evaluator}: subscribe and query"),
                        flows: INGRESS,
                        messages: READ_REQUESTS,
                        keys: everything.clone(),
                    },
                    Rule {
                        id: format!("{evaluator}: receive everything"),
                        flows: EGRESS,
                        messages: &[
                            "put",
                            "delete",
                            "reply",
                            "liveliness_token",
                            "declare_subscriber",
                        ],
                        keys: everything.clone(),
                    },
                ],
            );
        }
        for agent in &self.agents {
            add(&agent.identity, self.agent_rules(agent));
        }
        json!({
            "enabled": true,
            "default_permission": "deny",
            "rules": rules,
            "subjects": subjects,
            "policies": policies,
        })
    }

    /// Each identity with its role, for the command's report.
    pub fn identities(&self) -> Vec<IdentityReport> {
        let plain = |role, identity: &String| IdentityReport {
            identity: identity.clone(),
            role,
            vehicles: Vec::new(),
            privileged: false,
        };
        self.simulators
            .iter()
            .map(|s| plain("simulator", s))
            .chain(self.evaluators.iter().map(|e| plain("evaluator", e)))
            .chain(self.agents.iter().map(|a| IdentityReport {
                identity: a.identity.clone(),
                role: "agent",
                vehicles: a.vehicles.clone(),
                privileged: a.privileged,
            }))
            .collect()
    }
}

/// Writes the router's Zenoh config: `base` (for example the `router.json5`
/// of `detrive certs`, with its TLS settings; comments are not kept) with
/// the roster's `access_control` block in place of any it had.
pub fn write_router_config(
    roster: &Roster,
    base: Option<&Path>,
    out: &Path,
) -> Result<AclReport, AclError> {
    let mut config = match base {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|source| AclError::Io {
                path: path.to_owned(),
                source,
            })?;
            json5::from_str::<Value>(&text).map_err(|e| AclError::Parse {
                path: path.to_owned(),
                reason: e.to_string(),
            })?
        }
        None => json!({ "scouting": { "multicast": { "enabled": false } } }),
    };
    let Some(object) = config.as_object_mut() else {
        return Err(AclError::Parse {
            path: base.map(Path::to_owned).unwrap_or_default(),
            reason: "a Zenoh config is an object".into(),
        });
    };
    object.insert("access_control".into(), roster.access_control());
    let text = serde_json::to_string_pretty(&config).unwrap_or_default();
    std::fs::write(out, text + "\n").map_err(|source| AclError::Io {
        path: out.to_owned(),
        source,
    })?;
    Ok(AclReport {
        router_config: out.to_owned(),
        identities: roster.identities(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn roster(text: &str) -> Result<Roster, AclError> {
        let roster: Roster = json5::from_str(text).map_err(|e| AclError::Parse {
            path: "test".into(),
            reason: e.to_string(),
        })?;
        roster.check().map(|()| roster)
    }

    const LAB: &str = r#"{
        world: "lab",
        simulators: ["sim"],
        evaluators: ["judge"],
        agents: [
            { identity: "a", vehicles: ["ego0", "ego1"] },
            { identity: "t", vehicles: ["ego2"], privileged: true },
        ],
    }"#;

    fn rule<'a>(acl: &'a Value, id: &str) -> &'a Value {
        acl["rules"]
            .as_array()
            .and_then(|rules| rules.iter().find(|r| r["id"] == id))
            .unwrap_or_else(|| panic!("no rule {id:?} in {acl:#}"))
    }

    fn keys(rule: &Value) -> Vec<&str> {
        rule["key_exprs"]
            .as_array()
            .map(|k| k.iter().filter_map(Value::as_str).collect())
            .unwrap_or_default()
    }

    #[test]
    fn an_agent_acts_on_and_observes_only_its_vehicles() {
        let acl = roster(LAB).unwrap().access_control();
        assert_eq!(acl["default_permission"], "deny");
        assert_eq!(
            keys(rule(&acl, "a: drive its vehicles")),
            ["detrive/v1/lab/ego0/action", "detrive/v1/lab/ego1/action"]
        );
        assert_eq!(
            rule(&acl, "a: drive its vehicles")["flows"],
            json!(["ingress"])
        );
        let observed = keys(rule(&acl, "a: observe its vehicles"));
        assert!(observed.contains(&"detrive/v1/lab/ego1/camera/*"));
        assert!(observed.iter().all(|k| !k.contains("ego2")));
        assert!(observed.iter().all(|k| !k.contains("events")));
        assert!(observed.iter().all(|k| !k.contains("privileged")));
        // The training agent reads its vehicle's privileged keys, nobody else's.
        let trainer = keys(rule(&acl, "t: observe its vehicles"));
        assert!(trainer.contains(&"detrive/v1/lab/ego2/privileged/*"));
        assert!(trainer.iter().all(|k| !k.contains("ego0")));
    }

    #[test]
    fn every_identity_has_a_subject_and_a_policy_naming_existing_rules() {
        let acl = roster(LAB).unwrap().access_control();
        let rule_ids: BTreeSet<&str> = acl["rules"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|r| r["id"].as_str())
            .collect();
        let policies = acl["policies"].as_array().unwrap();
        assert_eq!(policies.len(), 4);
        for policy in policies {
            for id in policy["rules"].as_array().unwrap() {
                assert!(
                    rule_ids.contains(id.as_str().unwrap()),
                    "{id} is not a rule"
                );
            }
        }
        assert_eq!(
            acl["subjects"][0],
            json!({ "id": "sim", "cert_common_names": ["sim"] })
        );
        // The evaluator publishes nothing.
        let judge_ingress = rule(&acl, "judge: subscribe and query")["messages"].clone();
        assert!(!judge_ingress.as_array().unwrap().contains(&json!("put")));
    }

    #[test]
    fn user_names_and_every_world() {
        let acl = roster(r#"{ auth: "usrpwd", simulators: ["sim"], agents: [{ identity: "a", vehicles: ["ego0"] }] }"#)
            .unwrap()
            .access_control();
        assert_eq!(acl["subjects"][1], json!({ "id": "a", "usernames": ["a"] }));
        assert_eq!(
            keys(rule(&acl, "a: drive its vehicles")),
            ["detrive/v1/*/ego0/action"]
        );
    }

    #[test]
    fn bad_rosters_are_refused_with_the_reason() {
        for (text, says) in [
            (r#"{ simulators: [] }"#, "no simulators"),
            (
                r#"{ simulators: ["x"], evaluators: ["x"] }"#,
                "appears twice",
            ),
            (
                r#"{ simulators: ["s"], agents: [{ identity: "a", vehicles: [] }] }"#,
                "no vehicles",
            ),
            (r#"{ simulators: [" "] }"#, "empty identity"),
        ] {
            let err = roster(text).unwrap_err().to_string();
            assert!(err.contains(says), "{text}: {err}");
        }
        // Typos are not ignored, and neither are bad vehicle ids.
        assert!(roster(r#"{ simulators: ["s"], agent: [] }"#).is_err());
        assert!(
            roster(r#"{ simulators: ["s"], agents: [{ identity: "a", vehicles: ["a/b"] }] }"#)
                .is_err()
        );
    }

    #[test]
    fn the_config_is_the_base_with_the_block_and_zenoh_reads_it() {
        let dir = std::env::temp_dir().join(format!("detrive-acl-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let base = dir.join("base.json5");
        std::fs::write(
            &base,
            "{ // a comment\n mode: 'router', access_control: { enabled: false } }",
        )
        .unwrap();
        let out = dir.join("router.json5");
        let report = write_router_config(&roster(LAB).unwrap(), Some(&base), &out).unwrap();
        assert_eq!(report.identities.len(), 4);
        let config = zenoh::Config::from_file(&out).unwrap();
        assert_eq!(config.get_json("access_control/enabled").unwrap(), "true");
        assert_eq!(config.get_json("mode").unwrap(), "\"router\"");
    }
}
