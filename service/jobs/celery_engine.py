"""The ``celery`` engine: jobs run on Celery workers (``wallbuilder worker``) over RabbitMQ.

Late acknowledgement + reject-on-worker-lost + prefetch 1: a message is acknowledged only
after ``run_job`` returns, so a worker that dies mid-job (even SIGKILL) leaves the message to
be redelivered to another worker, which takes the job over (its heartbeat has stopped). No
result backend: the database is the record. Workers read ``DATABASE_URL`` themselves (it is
not sent over the broker), so they must share the service's database.
"""
from __future__ import annotations

import logging
import os
from functools import lru_cache

from celery import Celery

from service.settings import get_settings

log = logging.getLogger(__name__)

TASK_NAME = "wallbuilder.run_job"


@lru_cache(maxsize=4)
def make_celery(broker_url: str, queue: str) -> Celery:
    app = Celery("wallbuilder", broker=broker_url, set_as_current=False)
    app.conf.update(
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,
        task_ignore_result=True,
        task_default_queue=queue,
        task_serializer="json",
        accept_content=["json"],
        broker_connection_retry_on_startup=True,
        worker_hijack_root_logger=False,
        worker_send_task_events=False,
        broker_heartbeat=10,
        task_time_limit=get_settings().job_timeout_s + 60,  # [s] hard limit; the service fails the job first
        # recycle a pool process after N jobs or once its resident memory passed the mark [KiB]
        worker_max_tasks_per_child=get_settings().worker_max_jobs or None,
        worker_max_memory_per_child=(get_settings().worker_max_rss_bytes // 1024) or None,
    )

    from celery.signals import worker_process_init

    @worker_process_init.connect(weak=False)
    def _limit_memory(**_kw) -> None:  # each pool process under the job memory limit (RLIMIT_AS)
        from service.jobs.local import set_memory_limit

        set_memory_limit(get_settings().job_memory_bytes)

    @app.task(name=TASK_NAME, bind=True, acks_late=True, reject_on_worker_lost=True)
    def run_job_task(self, job_id: str, reclaim: bool = False) -> str:
        from service.jobs.runner import run_job

        redelivered = reclaim or bool((self.request.delivery_info or {}).get("redelivered"))
        outcome = run_job(job_id, redelivered=redelivered)
        if redelivered and outcome == "running elsewhere":
            # The lost worker's heartbeat is not stale yet: look again once it must be.
            s = get_settings()
            raise self.retry(kwargs={"job_id": job_id, "reclaim": True}, args=(),
                             countdown=3 * s.heartbeat_s + 0.5, max_retries=5)
        return outcome

    return app


def celery_app() -> Celery:
    s = get_settings()
    return make_celery(s.broker_url, s.celery_queue)


class CeleryEngine:
    """Queue job ids on the broker; the workers run them."""

    name = "celery"

    def __init__(self, broker_url: str, queue: str, database_url: str) -> None:
        self.app = make_celery(broker_url, queue)
        self.queue = queue
        self.database_url = database_url

    def start(self) -> None:
        pass

    def submit(self, job_id: str) -> None:
        self.app.send_task(TASK_NAME, args=[job_id], queue=self.queue)

    def ping(self) -> bool:
        try:
            with self.app.connection_for_write() as conn:
                conn.ensure_connection(max_retries=1, timeout=2)
            return True
        except Exception:
            return False

    def shutdown(self, timeout: float = 5.0) -> None:
        pass


def worker_main(concurrency: int, queue: str, loglevel: str = "INFO") -> None:
    """Run a Celery worker in this process (``wallbuilder worker``); its pool processes inherit
    the headless GL backend chosen here before mujoco is imported (renders)."""
    from service.jobs.render import prepare_process
    from service.jobs.runner import warm_up

    prepare_process()
    warm_up()
    app = celery_app()
    app.worker_main([
        "worker", f"--queues={queue}", f"--concurrency={concurrency}", "--prefetch-multiplier=1",
        "--pool=prefork", f"--loglevel={loglevel}", "--without-gossip", "--without-mingle",
        f"--hostname=wallbuilder-{os.getpid()}@%h",
    ])
