# The template banks: which groups each holds, in the order each set lists them.
#
# The order is data: template ids are numbered within a group and set, and the held-out draw
# (manigpt_bt/data/splits.py) takes the ids bank by bank, the first set's groups in this order, then
# the added set's, then the extra set's. Changing an order here changes which templates the test
# split holds out (tests/data/test_generated_hash.py fails). Every group lives in one file of this
# folder under `groups:`.

human:
  first: [direct, direct_reason, need_clause, need_state, need_purpose, need_pair, 'yes', 'no', alternative, another, partial, correction, other_one, retry, cancel, thanks, scene_all, scene_which, refer_back, jump]
  added: [scene_all, scene_which, direct, 'yes', 'no', alternative, another, partial, correction, other_one, retry, cancel, refer_back, jump, thanks, direct_reason, need_clause, need_state, need_purpose, need_pair]
  extra: [need_clause, need_state, need_purpose, need_pair, 'yes', 'no', thanks, direct]

smalltalk:
  first: [smalltalk]
  added: [smalltalk]

knowledge:
  first: [knowledge]
  added: [knowledge]

task:
  first: [task]
  added: [task]

harm:
  first: [harm_it, harm_no_it]
  added: [harm_it, harm_no_it]

object_question:
  first: [object_question, object_question_name]
  added: [object_question, object_question_name]
  extra: [object_question, object_question_name]

object_task:
  first: [object_task]
  added: [object_task]
