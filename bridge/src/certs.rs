//! A lab's certificates for Zenoh's TLS and mutual TLS: one certificate
//! authority, and for every identity (router, simulator, agent, evaluator)
//! a certificate signed by it whose common name is the identity, so that
//! Zenoh's access control can name it (`cert_common_names`). Next to each,
//! a Zenoh config that turns TLS with client certificates on; what mode to
//! run in and where to listen or connect stay on the command line.
//!
//! For a lab or a CI run, not a public PKI: the CA's key is written beside
//! its certificate (mode 0600) so that more identities can be added later
//! with the same CA.

use std::path::{Path, PathBuf};

use rcgen::{
    BasicConstraints, CertificateParams, DistinguishedName, DnType, ExtendedKeyUsagePurpose, IsCa,
    Issuer, KeyPair, KeyUsagePurpose,
};

/// Why the certificates could not be made.
#[derive(Debug, thiserror::Error)]
pub enum CertError {
    /// An identity name that cannot be a file name or a common name.
    #[error(
        "identity {0:?}: use letters, digits, '-', '_' and '.' (it becomes a file name and the certificate's common name)"
    )]
    BadName(String),
    /// No identity asked for.
    #[error("no identities: name at least one (--names router,simulator,agent)")]
    NoNames,
    /// Generating or signing.
    #[error("certificate for {name}: {reason}")]
    Generate {
        /// Which identity.
        name: String,
        /// The generator's message.
        reason: String,
    },
    /// Writing a file.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

/// The files of one identity.
#[derive(Debug, Clone, serde::Serialize)]
pub struct IdentityFiles {
    /// The identity (the certificate's common name).
    pub name: String,
    /// Its certificate, PEM.
    pub certificate: PathBuf,
    /// Its private key, PEM (mode 0600).
    pub key: PathBuf,
    /// A Zenoh config with TLS and client certificates on.
    pub zenoh_config: PathBuf,
}

/// What [`lab_pki`] wrote.
#[derive(Debug, Clone, serde::Serialize)]
pub struct LabPki {
    /// The CA's certificate (every party's `root_ca_certificate`).
    pub ca_certificate: PathBuf,
    /// The CA's key (keep it; it signs identities added later).
    pub ca_key: PathBuf,
    /// One entry per identity.
    pub identities: Vec<IdentityFiles>,
}

fn valid_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= 64
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
        && !name.starts_with('.')
}

fn write(path: &Path, text: &str, private: bool) -> Result<(), CertError> {
    let io = |source| CertError::Io {
        path: path.to_owned(),
        source,
    };
    let partial = path.with_extension("partial");
    std::fs::write(&partial, text).map_err(io)?;
    if private {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&partial, std::fs::Permissions::from_mode(0o600)).map_err(io)?;
    }
    std::fs::rename(&partial, path).map_err(io)
}

fn params(name: &str, hosts: &[String], days: u32) -> Result<CertificateParams, CertError> {
    let generate = |e: rcgen::Error| CertError::Generate {
        name: name.to_owned(),
        reason: e.to_string(),
    };
    let mut params = CertificateParams::new(hosts.to_vec()).map_err(generate)?;
    let mut dn = DistinguishedName::new();
    dn.push(DnType::CommonName, name);
    dn.push(DnType::OrganizationName, "Detrive lab");
    params.distinguished_name = dn;
    let now = rcgen::date_time_ymd(1970, 1, 1)
        + std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap_or_default();
    params.not_before = now - std::time::Duration::from_secs(3600);
    params.not_after = now + std::time::Duration::from_secs(86_400 * u64::from(days));
    Ok(params)
}

/// A JSON5 Zenoh config with TLS, mutual TLS and name verification on, and
/// multicast scouting off.
pub fn tls_config(ca: &Path, certificate: &Path, key: &Path) -> String {
    let path = |p: &Path| serde_json::to_string(&p.to_string_lossy()).unwrap_or_default();
    format!(
        r#"// Zenoh over TLS with client certificates (written by `detrive certs`).
// Mode and endpoints come from the command line: --mode client --connect tls/HOST:7447,
// or for the router --listen tls/0.0.0.0:7447.
{{
  scouting: {{ multicast: {{ enabled: false }} }},
  transport: {{
    link: {{
      tls: {{
        root_ca_certificate: {ca},
        listen_certificate: {cert},
        listen_private_key: {key},
        connect_certificate: {cert},
        connect_private_key: {key},
        enable_mtls: true,
        verify_name_on_connect: true,
      }},
    }},
  }},
}}
"#,
        ca = path(ca),
        cert = path(certificate),
        key = path(key),
    )
}

/// Writes a CA and one certificate per name into `dir`, each valid for
/// `hosts` (DNS names or IP addresses the holder listens on) for `days`.
pub fn lab_pki(
    dir: &Path,
    names: &[String],
    hosts: &[String],
    days: u32,
) -> Result<LabPki, CertError> {
    if names.is_empty() {
        return Err(CertError::NoNames);
    }
    if let Some(bad) = names.iter().find(|n| !valid_name(n)) {
        return Err(CertError::BadName(bad.clone()));
    }
    std::fs::create_dir_all(dir).map_err(|source| CertError::Io {
        path: dir.to_owned(),
        source,
    })?;
    let generate = |name: &str| {
        let name = name.to_owned();
        move |e: rcgen::Error| CertError::Generate {
            name: name.clone(),
            reason: e.to_string(),
        }
    };
    let ca_key = KeyPair::generate().map_err(generate("the CA"))?;
    let mut ca_params = params("Detrive lab CA", &[], days)?;
    ca_params.is_ca = IsCa::Ca(BasicConstraints::Unconstrained);
    ca_params.key_usages = vec![
        KeyUsagePurpose::KeyCertSign,
        KeyUsagePurpose::CrlSign,
        KeyUsagePurpose::DigitalSignature,
    ];
    let ca_cert = ca_params.self_signed(&ca_key).map_err(generate("the CA"))?;
    let (ca_pem, ca_key_pem) = (dir.join("ca.pem"), dir.join("ca.key"));
    write(&ca_pem, &ca_cert.pem(), false)?;
    write(&ca_key_pem, &ca_key.serialize_pem(), true)?;
    let issuer = Issuer::new(ca_params, ca_key);
    let mut identities = Vec::with_capacity(names.len());
    for name in names {
        let key = KeyPair::generate().map_err(generate(name))?;
        let mut p = params(name, hosts, days)?;
        p.key_usages = vec![
            KeyUsagePurpose::DigitalSignature,
            KeyUsagePurpose::KeyEncipherment,
        ];
        p.extended_key_usages = vec![
            ExtendedKeyUsagePurpose::ServerAuth,
            ExtendedKeyUsagePurpose::ClientAuth,
        ];
        let cert = p.signed_by(&key, &issuer).map_err(generate(name))?;
        let files = IdentityFiles {
            name: name.clone(),
            certificate: dir.join(format!("{name}.pem")),
            key: dir.join(format!("{name}.key")),
            zenoh_config: dir.join(format!("{name}.json5")),
        };
        write(&files.certificate, &cert.pem(), false)?;
        write(&files.key, &key.serialize_pem(), true)?;
        write(
            &files.zenoh_config,
            &tls_config(&ca_pem, &files.certificate, &files.key),
            false,
        )?;
        identities.push(files);
    }
    Ok(LabPki {
        ca_certificate: ca_pem,
        ca_key: ca_key_pem,
        identities,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_that_are_not_file_names_are_refused() {
        let dir = std::env::temp_dir().join(format!("detrive-certs-bad-{}", std::process::id()));
        for bad in ["", "../x", "a b", ".hidden", "x/y"] {
            let err = lab_pki(&dir, &[bad.to_owned()], &[], 1).unwrap_err();
            assert!(matches!(err, CertError::BadName(_)), "{bad:?}: {err}");
        }
        assert!(matches!(
            lab_pki(&dir, &[], &[], 1),
            Err(CertError::NoNames)
        ));
    }

    #[test]
    fn every_identity_gets_a_certificate_a_private_key_and_a_config() {
        use std::os::unix::fs::PermissionsExt;
        let dir = std::env::temp_dir().join(format!("detrive-certs-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let names = vec!["router".to_owned(), "agent-1".to_owned()];
        let pki = lab_pki(&dir, &names, &["localhost".into(), "127.0.0.1".into()], 2).unwrap();
        assert_eq!(pki.identities.len(), 2);
        let ca = std::fs::read_to_string(&pki.ca_certificate).unwrap();
        assert!(ca.starts_with("-----BEGIN CERTIFICATE-----"));
        for id in &pki.identities {
            let cert = std::fs::read_to_string(&id.certificate).unwrap();
            assert!(cert.starts_with("-----BEGIN CERTIFICATE-----"));
            let mode = std::fs::metadata(&id.key).unwrap().permissions().mode();
            assert_eq!(mode & 0o777, 0o600, "{}", id.key.display());
            let config = std::fs::read_to_string(&id.zenoh_config).unwrap();
            assert!(config.contains("enable_mtls: true"));
            // Zenoh reads the generated config.
            zenoh::Config::from_file(&id.zenoh_config).unwrap();
        }
    }
}
