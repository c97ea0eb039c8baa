//! `graspkit db`: the grasp database (import, export, list, review).

use crate::error::{CliResult, emit, print_json};
use clap::{Args, Subcommand};
use graspkit::db::{export_grasps, import_file, list_objects, review_grasps};
use graspkit::{Review, Syntax};
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum DbCommand {
    /// Import a grasp file (YAML or JSON) in one transaction: all of it or nothing.
    #[command(
        after_help = "Examples:\n  graspkit db import bottle_grasps.yaml --db grasps.db\n  graspkit db import new.json --db grasps.db --replace"
    )]
    Import {
        file: PathBuf,
        #[arg(long)]
        db: PathBuf,
        /// Remove the object's grasps for this gripper first (same transaction).
        #[arg(long)]
        replace: bool,
    },
    /// Write an object's grasps (rejected ones left out) as a grasp file.
    #[command(
        after_help = "Examples:\n  graspkit db export --db grasps.db --object bottle -o bottle.yaml"
    )]
    Export {
        #[arg(long)]
        db: PathBuf,
        #[arg(long)]
        object: String,
        /// Gripper (default: the one with most grasps of this object).
        #[arg(long)]
        gripper: Option<String>,
        /// Output file (default: stdout, YAML; the extension picks the syntax).
        #[arg(short, long)]
        out: Option<PathBuf>,
    },
    /// Objects and their grasp counts per gripper (accepted, rejected).
    List {
        #[arg(long)]
        db: PathBuf,
        #[arg(long)]
        json: bool,
    },
    /// Check a database: SQLite's integrity check, then every stored grasp read back.
    #[command(after_help = "Examples:\n  graspkit db check --db grasps.db")]
    Check {
        #[arg(long)]
        db: PathBuf,
        #[arg(long)]
        json: bool,
    },
    /// Human review: accept or reject grasps by id (selection skips rejected ones).
    #[command(
        after_help = "Examples:\n  graspkit db review --db grasps.db --reject 12 40 --reason \"fingers hit the handle\"\n  graspkit db review --db grasps.db --accept 3"
    )]
    Review(ReviewArgs),
}

#[derive(Args)]
#[command(group(clap::ArgGroup::new("verdict").required(true).args(["accept", "reject", "reset"])))]
pub struct ReviewArgs {
    #[arg(long)]
    pub db: PathBuf,
    #[arg(long, num_args = 1.., value_name = "ID")]
    pub accept: Vec<i64>,
    #[arg(long, num_args = 1.., value_name = "ID")]
    pub reject: Vec<i64>,
    /// Back to pending.
    #[arg(long, num_args = 1.., value_name = "ID")]
    pub reset: Vec<i64>,
    #[arg(long)]
    pub reason: Option<String>,
}

pub fn run(cmd: DbCommand) -> CliResult {
    match cmd {
        DbCommand::Import { file, db, replace } => {
            let r = import_file(&db, &file, replace)?;
            eprintln!(
                "imported {} grasps of {} with {} into {}{}",
                r.imported,
                r.object,
                r.gripper,
                db.display(),
                if r.replaced > 0 {
                    format!(" (replaced {})", r.replaced)
                } else {
                    String::new()
                }
            );
            Ok(())
        }
        DbCommand::Export {
            db,
            object,
            gripper,
            out,
        } => {
            let f = export_grasps(&db, &object, gripper.as_deref())?;
            match out {
                Some(p) => {
                    let syntax = Syntax::from_path(&p).unwrap_or(Syntax::Yaml);
                    graspkit::error::write_file(&p, f.to_text(syntax).as_bytes())?;
                    eprintln!("wrote {} grasps to {}", f.grasps.len(), p.display());
                    Ok(())
                }
                None => emit(&f.to_text(Syntax::Yaml)),
            }
        }
        DbCommand::List { db, json } => {
            let objects = list_objects(&db)?;
            if json {
                return print_json(&objects);
            }
            emit(&graspkit::text::objects_table(&objects))
        }
        DbCommand::Check { db, json } => {
            let c = graspkit::db::check_db(&db)?;
            if json {
                return print_json(&c);
            }
            emit(&format!(
                "{}: sound ({} objects, {} grasps read back)\n",
                db.display(),
                c.objects,
                c.grasps
            ))
        }
        DbCommand::Review(a) => {
            let (ids, review) = if !a.accept.is_empty() {
                (a.accept, Review::Accepted)
            } else if !a.reject.is_empty() {
                (a.reject, Review::Rejected)
            } else {
                (a.reset, Review::Pending)
            };
            let n = review_grasps(&a.db, &ids, review, a.reason.as_deref())?;
            eprintln!("{n} grasps marked {}", review.as_str());
            Ok(())
        }
    }
}
