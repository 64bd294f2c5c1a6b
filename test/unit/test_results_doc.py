"""tools/results_doc.py: each tool's section of doc/results.md, and nothing else, rewritten."""
import multiprocessing

import pytest

from warmup_project.tools.results_doc import ResultsDocError, replace_section, write_section


def test_a_section_is_replaced_and_the_others_kept(tmp_path):
    path = str(tmp_path / 'results.md')
    write_section(path, 'eval-square', 'square v1\n')
    write_section(path, 'bench-sim', 'sim\n')
    write_section(path, 'eval-square', 'square v2\n')
    text = open(path).read()
    assert 'square v2' in text and 'square v1' not in text and 'sim' in text
    assert text.count('<!-- BEGIN eval-square -->') == 1


def test_a_new_section_goes_after_the_one_named_or_else_at_the_end():
    text = '# r\n\n<!-- BEGIN a -->\na\n<!-- END a -->\n\n<!-- BEGIN b -->\nb\n<!-- END b -->\n'
    text = replace_section(text, 'a-fresh', 'fresh', after='a')
    assert text.index('END a -->') < text.index('BEGIN a-fresh') < text.index('BEGIN b -->')
    text = replace_section(text, 'c', 'c', after='missing')
    assert text.rstrip().endswith('<!-- END c -->')


def test_a_lost_end_marker_is_refused_not_let_swallow_the_sections_after_it():
    text = ('<!-- BEGIN a -->\nold a\n\n<!-- BEGIN b -->\nb\n<!-- END b -->\n')
    with pytest.raises(ResultsDocError):
        replace_section(text, 'a', 'new a')
    twice = '<!-- BEGIN a -->\n1\n<!-- END a -->\n<!-- BEGIN a -->\n2\n<!-- END a -->\n'
    with pytest.raises(ResultsDocError):
        replace_section(twice, 'a', 'new a')


def _writer(args):
    path, name = args
    for k in range(30):
        write_section(path, name, '%s %d\n' % (name, k))


def test_two_tools_writing_at_once_lose_nothing(tmp_path):
    path = str(tmp_path / 'results.md')
    with multiprocessing.get_context('fork').Pool(2) as pool:
        pool.map(_writer, [(path, 'eval-square'), (path, 'bench-sim')])
    text = open(path).read()
    assert text.startswith('# Measured results')
    assert 'eval-square 29' in text and 'bench-sim 29' in text
