"""plans.archived_at: deleting a plan with jobs archives it (its jobs and results stay readable)

Revision ID: 0003
Revises: 0002
Create Date: 2026-12-20 10:40:00

Issue 16 item 1. ``DELETE /v1/plans/{id}`` of a plan that has jobs sets ``archived_at``
instead of erasing the jobs and their artifacts; a plan without jobs is still deleted.
"""
from __future__ import annotations

from alembic import op
import sqlalchemy as sa


revision = '0003'
down_revision = '0002'
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table('plans', schema=None) as batch_op:
        batch_op.add_column(sa.Column('archived_at', sa.DateTime(timezone=True), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table('plans', schema=None) as batch_op:
        batch_op.drop_column('archived_at')
