"""Alembic environment of the experience store.

Run through ``en_behavior.storage`` (every store upgrades its database when it opens it),
which hands over an open connection inside a transaction: the whole upgrade and the
new ``alembic_version`` commit together or not at all.
"""

from alembic import context

connection = context.config.attributes.get("connection")
if connection is None:
    raise RuntimeError(
        "the experience store migrations run from en_behavior.storage "
        "(open_store upgrades a database when it opens it)"
    )

context.configure(connection=connection, render_as_batch=True)
with context.begin_transaction():
    context.run_migrations()
