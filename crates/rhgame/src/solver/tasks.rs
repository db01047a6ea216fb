//! Parallel tasks taken in a fixed order (paper Sec. 4: the searches of one
//! game's moves, shared among the threads).
//!
//! A search splits its work into a fixed list of tasks, heaviest first, so
//! that what each task computes never depends on the thread count. Rayon's
//! parallel iterators cut such a list into a few runs up front and let an
//! idle thread steal only runs not yet started: one thread can then work
//! through the heavy tasks at the head of the list while another, done
//! with the light ones, waits. Here each thread instead takes the next
//! task not yet taken, in list order (longest first, as in list
//! scheduling), until none is left.

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;

/// Runs `work` on tasks `0..tasks`, each thread taking the next task not
/// yet taken; returns what each task gave, in task order.
pub(crate) fn in_order<T: Send>(tasks: usize, work: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let workers = rayon::current_num_threads().min(tasks);
    if workers <= 1 {
        return (0..tasks).map(work).collect();
    }
    let next = AtomicUsize::new(0);
    let mut done: Vec<(usize, T)> = (0..workers)
        .into_par_iter()
        .with_max_len(1)
        .flat_map_iter(|_| {
            let mut mine = Vec::new();
            loop {
                let task = next.fetch_add(1, Ordering::Relaxed);
                if task >= tasks {
                    break;
                }
                mine.push((task, work(task)));
            }
            mine
        })
        .collect();
    done.sort_unstable_by_key(|&(task, _)| task);
    done.into_iter().map(|(_, found)| found).collect()
}

#[cfg(test)]
mod tests {
    use super::in_order;

    #[test]
    fn every_task_runs_once_and_results_keep_task_order() {
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            for tasks in [0, 1, 2, 7, 40] {
                let got = pool.install(|| in_order(tasks, |t| t * t));
                let want: Vec<usize> = (0..tasks).map(|t| t * t).collect();
                assert_eq!(got, want, "{threads} threads, {tasks} tasks");
            }
        }
    }
}
