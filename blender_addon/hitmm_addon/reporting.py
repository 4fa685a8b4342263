"""How an operator of the add-on reports a failure: one ERROR report 'HiTMM: <what went wrong>',
the same words in the scene's status line when it has one, and CANCELLED. No bpy."""

EXPECTED = (ValueError, RuntimeError)  # what hitmm and the add-on raise for bad input or a failed call


def report_failure(operator, error, status=None):
    """Reports error as the operator's ERROR (and 'Failed: ...' in status.last_status); returns
    {'CANCELLED'}."""
    if status is not None:
        status.last_status = f"Failed: {error}"
    operator.report({'ERROR'}, f"HiTMM: {error}")
    return {'CANCELLED'}


def run_reported(operator, work, status=None):
    """work()'s result (an operator's return set); a ValueError or RuntimeError it raises is
    reported by report_failure instead."""
    try:
        return work()
    except EXPECTED as e:
        return report_failure(operator, e, status)
