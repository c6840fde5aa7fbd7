"""stored sizes: plans.size_bytes and jobs.result_bytes, for the per-tenant storage quota

Revision ID: 0002
Revises: 0001
Create Date: 2026-12-20 10:50:00

The size [B] of a plan's stored document and of a job's stored result (their JSON text), so
that a tenant's stored bytes are one indexed sum (issue 19 item 3). Rows from before this
revision count as 0 until rewritten.
"""
from __future__ import annotations

from alembic import op
import sqlalchemy as sa


revision = '0002'
down_revision = '0001'
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table('plans') as batch:
        batch.add_column(sa.Column('size_bytes', sa.BigInteger(), nullable=False, server_default='0'))
    with op.batch_alter_table('jobs') as batch:
        batch.add_column(sa.Column('result_bytes', sa.BigInteger(), nullable=False, server_default='0'))


def downgrade() -> None:
    with op.batch_alter_table('jobs') as batch:
        batch.drop_column('result_bytes')
    with op.batch_alter_table('plans') as batch:
        batch.drop_column('size_bytes')
