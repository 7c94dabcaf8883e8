"""Meshes in different threads are independent, and so are error messages."""

import threading

import numpy as np

import pamesh


def test_each_thread_gets_its_own_error_messages():
    # pam_last_error_message is thread-local: a failure in one thread must
    # not change the message another thread's exception carries.
    rounds = 200
    failures = []

    def out_of_range():
        with pamesh.capsule() as mesh:
            for _ in range(rounds):
                try:
                    mesh.set_positions([4000000], [[0.0, 0.0, 0.0]])
                except pamesh.OutOfRangeError as error:
                    if "4000000" not in error.message:
                        failures.append(error.message)

    def non_finite():
        with pamesh.torus() as mesh:
            for _ in range(rounds):
                try:
                    mesh.set_positions([1], [[np.nan, 0.0, 0.0]])
                except pamesh.NonFiniteError as error:
                    if "4000000" in error.message or not error.message:
                        failures.append(error.message)

    threads = [threading.Thread(target=f) for f in (out_of_range, non_finite) * 2]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert failures == []


def test_meshes_edited_in_parallel_threads_stay_independent():
    results = {}

    def work(index):
        rng = np.random.default_rng(index)
        with pamesh.junction() as mesh:
            start = mesh.positions
            for _ in range(30):
                mesh.positions = mesh.positions + rng.normal(size=start.shape)
            for _ in range(30):
                mesh.undo()
            results[index] = np.array_equal(mesh.positions, start)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert results == {0: True, 1: True, 2: True, 3: True}
